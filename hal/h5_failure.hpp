#pragma once
// What HDF5 leaves behind when a write to a file fails (a full disk, a file-size limit, an I/O error): HDF5 1.10
// cannot close such a file, and its library teardown at process exit crashes on it (a segfault inside
// H5F__close_cb, whether or not the file was closed first). Every HDF5 writer here notes the failure; the command
// line's main() then ends the process without HDF5's teardown, once its message and exit code are out.
namespace stc::hal {

void note_hdf5_write_failure() noexcept;
bool hdf5_write_failed() noexcept;

/// Flushes stdio and ends the process with `code`, skipping the library teardown, when an HDF5 write failed;
/// otherwise returns `code`.
int exit_code_after_hdf5(int code);

}  // namespace stc::hal
