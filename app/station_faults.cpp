// The broken stations of `stc measure` (app/station_faults.hpp): parsing the options, applying them to a sample.
#include "app/station_faults.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>

#include "app/report.hpp"
#include "core/error.hpp"

namespace stc::app {
namespace {

/// "N" → the 0-based index of station N (1–14), or InputError naming `option`.
std::size_t parse_station(const std::string& text, const char* option, const std::string& item) {
  int n = 0;
  const char* end = text.data() + text.size();
  const auto [p, ec] = std::from_chars(text.data(), end, n);
  if (ec != std::errc() || p != end || n < 1 || n > static_cast<int>(control::kStations))
    throw InputError(option, "'" + item + "' is not a station number; expected 1 to 14");
  return static_cast<std::size_t>(n - 1);
}

control::StationMask parse_stations(const std::vector<std::string>& items, const char* option) {
  control::StationMask m = 0;
  for (const auto& it : items) m |= static_cast<control::StationMask>(1u << parse_station(it, option, it));
  return m;
}

void parse_gain(const std::string& item, StationFaults& f, control::StationMask& seen) {
  const auto colon = item.find(':');
  const std::string expected = "'" + item + "' is not N:G; expected a station 1 to 14 and a gain G > 0";
  if (colon == std::string::npos) throw InputError("gain_station", expected);
  const std::size_t i = parse_station(item.substr(0, colon), "gain_station", item);
  const std::string g_text = item.substr(colon + 1);
  char* end = nullptr;
  const double g = g_text.empty() ? 0.0 : std::strtod(g_text.c_str(), &end);
  if (g_text.empty() || end != g_text.c_str() + g_text.size() || !std::isfinite(g) || !(g > 0))
    throw InputError("gain_station", expected);
  if (control::has_station(seen, i))
    throw InputError("gain_station", "station " + std::to_string(i + 1) + " has two gains; expected one");
  seen |= static_cast<control::StationMask>(1u << i);
  f.gain[i] = g;
}

}  // namespace

StationFaults parse_station_faults(const std::vector<std::string>& dead, const std::vector<std::string>& stuck,
                                   const std::vector<std::string>& gain) {
  StationFaults f;
  f.dead = parse_stations(dead, "dead_station");
  f.stuck = parse_stations(stuck, "stuck_station");
  control::StationMask seen = 0;
  for (const auto& it : gain) parse_gain(it, f, seen);
  return f;
}

void StationFaults::freeze(std::size_t k, const control::Sample& at_k) {
  stuck_from_k = k;
  for (std::size_t i = 0; i < control::kStations; ++i)
    if (control::has_station(stuck, i)) stuck_psia[i] = at_k.p_psia[i];
}

void StationFaults::apply(control::Sample& s, std::size_t k) const {
  for (std::size_t i = 0; i < control::kStations; ++i) {
    if (k >= gain_from_k) s.p_psia[i] *= gain[i];
    if (k >= stuck_from_k && control::has_station(stuck, i)) s.p_psia[i] = stuck_psia[i];
    if (control::has_station(dead, i)) s.p_psia[i] = control::Sample::kMissing;
  }
}

std::string stations_text(control::StationMask m) {
  std::string out;
  for (std::size_t i = 0; i < control::kStations; ++i)
    if (control::has_station(m, i)) out += (out.empty() ? "" : ",") + std::to_string(i + 1);
  return out.empty() ? "none" : out;
}

std::string gains_text(const StationFaults& f) {
  std::string out;
  for (std::size_t i = 0; i < control::kStations; ++i)
    if (f.gain[i] != 1.0) out += (out.empty() ? "" : ",") + std::to_string(i + 1) + ":" + format_double(f.gain[i]);
  return out.empty() ? "none" : out;
}

}  // namespace stc::app
