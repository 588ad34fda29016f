// The rig file read by its declared schema (scenarios/rig_file.hpp): every key defaults to hal::ComediConfig's value,
// the input channels are read only as a full list of 17, and a zero volts_per_deg is refused.
#include "scenarios/rig_file.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "core/format.hpp"
#include "core/input_file.hpp"
#include "scenarios/schema.hpp"
#include "scenarios/yaml_input.hpp"

namespace stc::scenario {
namespace {

std::vector<Field> rig_fields() {
  const hal::ComediConfig d;
  const std::string ch = "analog_input.channels[].";
  return {
      {"device", "path", d.device, "the comedi device file"},
      {"sample_rate_hz", "number", format_shortest(d.sample_rate_hz), "the scan rate; it must equal the scenario's sample_rate_hz", 1.0, 100000.0, "1 <= sample_rate_hz <= 100000"},
      {"analog_input", "map", "", "the 17 input channels"},
      {"analog_input.subdevice", "integer", std::to_string(d.ai_subdevice), "the analog-input subdevice (-1: the first)", -1, 64, "-1 <= subdevice <= 64"},
      {"analog_input.aref", "ground | common | diff | other", "diff", "the analog reference"},
      {"analog_input.channels", "list of 17 maps", "", "stations 1-14, P0, T0, phi_meas, in that order (all 17 when given)"},
      {ch + "channel", "integer", "its position", "the board channel", 0, 255, "0 <= channel <= 255"},
      {ch + "range", "integer", "0", "the comedi range index (0: the widest)", 0, 64, "0 <= range <= 64"},
      {ch + "slope", "number", "Table G.1's (T0: 100 R/V at 459.67 R; phi: 3 deg/V)", "volts to the channel's unit: value = slope * volts + intercept", -1e6, 1e6, "-1e6 <= slope <= 1e6"},
      {ch + "intercept", "number", "Table G.1's", "the intercept", -1e6, 1e6, "-1e6 <= intercept <= 1e6"},
      {"analog_output", "map", "", "the ramp command"},
      {"analog_output.subdevice", "integer", std::to_string(d.ao_subdevice), "the analog-output subdevice (-1: the first)", -1, 64, "-1 <= subdevice <= 64"},
      {"analog_output.channel", "integer", std::to_string(d.ao_channel), "the board channel", 0, 255, "0 <= channel <= 255"},
      {"analog_output.range", "integer", std::to_string(d.ao_range), "the comedi range index", 0, 64, "0 <= range <= 64"},
      {"analog_output.volts_per_deg", "number", format_shortest(d.ao_volts_per_deg), "volts = volts_at_zero_deg + volts_per_deg * deg (not 0)", -10.0, 10.0, "-10 <= volts_per_deg <= 10"},
      {"analog_output.volts_at_zero_deg", "number", format_shortest(d.ao_volts_at_zero_deg), "the command's offset, V", -10.0, 10.0, "-10 <= volts_at_zero_deg <= 10"},
  };
}

void read_inputs(const YamlNode& ai, hal::ComediConfig& c) {
  c.ai_subdevice = ai.integer("subdevice", c.ai_subdevice);
  if (ai.has("aref")) {
    const std::string s = ai.choice("aref");
    c.aref = s == "ground" ? hal::Aref::ground : s == "common" ? hal::Aref::common : s == "other" ? hal::Aref::other : hal::Aref::diff;
  }
  if (!ai.has("channels")) return;
  const YAML::Node list = ai.get("channels");
  if (!list.IsSequence() || list.size() != hal::kChannels)
    ai.fail("channels", "expected a list of 17 channels (stations 1-14, P0, T0, phi_meas)");
  const std::vector<YamlNode> chans = ai.maps("channels", "{channel, range, slope, intercept}");
  for (std::size_t i = 0; i < hal::kChannels; ++i) {
    const YamlNode& n = chans[i];
    c.ai_channel[i] = static_cast<unsigned>(n.integer("channel", static_cast<long long>(c.ai_channel[i])));
    c.ai_range[i] = static_cast<unsigned>(n.integer("range", static_cast<long long>(c.ai_range[i])));
    c.channels.scale[i].per_volt = n.number("slope", c.channels.scale[i].per_volt);
    c.channels.scale[i].offset = n.number("intercept", c.channels.scale[i].offset);
  }
}

void read_output(const YamlNode& ao, hal::ComediConfig& c) {
  c.ao_subdevice = ao.integer("subdevice", c.ao_subdevice);
  c.ao_channel = static_cast<unsigned>(ao.integer("channel", static_cast<long long>(c.ao_channel)));
  c.ao_range = static_cast<unsigned>(ao.integer("range", static_cast<long long>(c.ao_range)));
  c.ao_volts_per_deg = ao.number("volts_per_deg", c.ao_volts_per_deg);
  c.ao_volts_at_zero_deg = ao.number("volts_at_zero_deg", c.ao_volts_at_zero_deg);
  if (c.ao_volts_per_deg == 0.0) ao.fail("volts_per_deg", "must not be 0");
}

}  // namespace

const Schema& rig_schema() {
  static const Schema schema("rig file", rig_fields());
  return schema;
}

hal::ComediConfig parse_rig_file(const std::string& text, const std::string& file) {
  const YamlNode root = YamlNode::parse(text, file, &rig_schema());
  hal::ComediConfig c;
  c.device = root.text("device", c.device);
  c.sample_rate_hz = root.number("sample_rate_hz", c.sample_rate_hz);
  if (root.has("analog_input")) read_inputs(root.child("analog_input"), c);
  if (root.has("analog_output")) read_output(root.child("analog_output"), c);
  return c;
}

hal::ComediConfig load_rig_file(const std::string& file) {
  return parse_rig_file(read_input_file(file, "rig", kYamlMaxBytes), file);
}

}  // namespace stc::scenario
