#include "scenarios/rig_file.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "scenarios/yaml_input.hpp"

namespace stc::scenario {
namespace {

struct R {
  const std::string& file;
  [[noreturn]] void fail(const YAML::Node& at, const std::string& path, const std::string& what) const {
    throw YamlError(file, at.Mark(), path, what);
  }
  void keys(const YAML::Node& n, const std::string& path, std::initializer_list<const char*> allowed) const {
    if (!n.IsMap()) fail(n, path, "expected a map");
    for (const auto& kv : n) {
      const std::string k = kv.first.Scalar();
      bool ok = false;
      std::string list;
      for (const char* a : allowed) {
        ok = ok || k == a;
        list += (list.empty() ? "" : ", ") + std::string(a);
      }
      if (!ok) fail(kv.first, path.empty() ? k : path + "." + k, "unknown key; expected one of " + list);
    }
  }
  double num(const YAML::Node& n, const std::string& path, double lo, double hi) const {
    double x = 0.0;
    if (!n.IsScalar() || !YAML::convert<double>::decode(n, x) || !std::isfinite(x))
      fail(n, path, "expected a finite number");
    if (!(x >= lo && x <= hi)) fail(n, path, "out of range; expected " + std::to_string(lo) + " to " + std::to_string(hi));
    return x;
  }
};

}  // namespace

hal::ComediConfig parse_rig_file(const std::string& text, const std::string& file) {
  YAML::Node doc;
  try {
    doc = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw YamlError(file, e.mark, "", e.msg);
  }
  R r{file};
  r.keys(doc, "", {"device", "sample_rate_hz", "analog_input", "analog_output"});
  hal::ComediConfig c;
  if (doc["device"]) c.device = doc["device"].Scalar();
  if (doc["sample_rate_hz"]) c.sample_rate_hz = r.num(doc["sample_rate_hz"], "sample_rate_hz", 1.0, 100000.0);
  if (const YAML::Node ai = doc["analog_input"]) {
    r.keys(ai, "analog_input", {"subdevice", "aref", "channels"});
    if (ai["subdevice"]) c.ai_subdevice = static_cast<int>(r.num(ai["subdevice"], "analog_input.subdevice", -1, 64));
    if (const YAML::Node a = ai["aref"]) {
      const std::string s = a.Scalar();
      if (s == "ground") c.aref = hal::Aref::ground;
      else if (s == "common") c.aref = hal::Aref::common;
      else if (s == "diff") c.aref = hal::Aref::diff;
      else if (s == "other") c.aref = hal::Aref::other;
      else r.fail(a, "analog_input.aref", "'" + s + "' is not one of ground, common, diff, other");
    }
    if (const YAML::Node ch = ai["channels"]) {
      if (!ch.IsSequence() || ch.size() != hal::kChannels)
        r.fail(ch, "analog_input.channels", "expected a list of 17 channels (stations 1-14, P0, T0, phi_meas)");
      for (std::size_t i = 0; i < hal::kChannels; ++i) {
        const std::string p = "analog_input.channels[" + std::to_string(i) + "]";
        r.keys(ch[i], p, {"channel", "range", "slope", "intercept"});
        if (ch[i]["channel"]) c.ai_channel[i] = static_cast<unsigned>(r.num(ch[i]["channel"], p + ".channel", 0, 255));
        if (ch[i]["range"]) c.ai_range[i] = static_cast<unsigned>(r.num(ch[i]["range"], p + ".range", 0, 64));
        if (ch[i]["slope"]) c.channels.scale[i].per_volt = r.num(ch[i]["slope"], p + ".slope", -1e6, 1e6);
        if (ch[i]["intercept"]) c.channels.scale[i].offset = r.num(ch[i]["intercept"], p + ".intercept", -1e6, 1e6);
      }
    }
  }
  if (const YAML::Node ao = doc["analog_output"]) {
    r.keys(ao, "analog_output", {"subdevice", "channel", "range", "volts_per_deg", "volts_at_zero_deg"});
    if (ao["subdevice"]) c.ao_subdevice = static_cast<int>(r.num(ao["subdevice"], "analog_output.subdevice", -1, 64));
    if (ao["channel"]) c.ao_channel = static_cast<unsigned>(r.num(ao["channel"], "analog_output.channel", 0, 255));
    if (ao["range"]) c.ao_range = static_cast<unsigned>(r.num(ao["range"], "analog_output.range", 0, 64));
    if (ao["volts_per_deg"]) c.ao_volts_per_deg = r.num(ao["volts_per_deg"], "analog_output.volts_per_deg", -10, 10);
    if (ao["volts_at_zero_deg"]) c.ao_volts_at_zero_deg = r.num(ao["volts_at_zero_deg"], "analog_output.volts_at_zero_deg", -10, 10);
    if (c.ao_volts_per_deg == 0.0) r.fail(ao["volts_per_deg"], "analog_output.volts_per_deg", "must not be 0");
  }
  return c;
}

hal::ComediConfig load_rig_file(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw InputError("rig", "cannot open '" + file + "'");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_rig_file(ss.str(), file);
}

}  // namespace stc::scenario
