#pragma once
// Which of the two Mach numbers that share a value of A/A*, 4fL*/D or p0/p0* is wanted.

namespace stc::sim::gas {

enum class Branch { subsonic, supersonic };

}  // namespace stc::sim::gas
