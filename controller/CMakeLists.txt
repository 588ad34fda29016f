# stc_controller: measurement (measure/), identification (sysid/), design (design/) and the per-sample
# control stack. Knows nothing of SUNDIALS, YAML or hardware. Each part is its own static library in its
# folder; stc_controller gathers them.
add_library(stc_controller INTERFACE)
target_link_libraries(stc_controller INTERFACE stc_core Eigen3::Eigen)
foreach(part measure sysid design stack control)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
    target_link_libraries(stc_controller INTERFACE stc_${part})
  endif()
endforeach()
