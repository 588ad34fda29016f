#pragma once
// The leading edge of the captured shock train (docs/physics.md §7): the captured jump is one
// to three cells wide, so "where it is" needs a definition that does not depend on the grid's sampling. The
// LE is the steepest compression of the first jump: the face of largest dp/dx ahead of the first subsonic
// cell, refined inside the cell by the vertex of the parabola through that face's gradient and its two
// neighbours'. (The first sonic crossing is a poor LE: behind a partial jump the flow can stay slightly
// supersonic for most of an inch, and that distance is set by the dispersion switch, not by the shock.)
#include <vector>

namespace stc::sim {

/// Position of the steepest pressure rise among faces f_lo..f_hi (face f between cells f−1 and f), refined
/// by a parabola through the neighbouring face gradients. x_cell, x_face in any one length unit; p per cell.
double steepest_compression(const std::vector<double>& x_cell, const std::vector<double>& x_face,
                            const std::vector<double>& p, int f_lo, int f_hi);

}  // namespace stc::sim
