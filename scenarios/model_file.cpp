// MODEL.yaml (scenarios/model_file.hpp): its declared schema (format stc-model-1), the reader section by section (a bad
// term located at its list entry), the writer in the same key order, and the provenance's FNV-1a 64-bit file hash.
#include "scenarios/model_file.hpp"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <limits>
#include <stdexcept>

#include "core/atomic_file.hpp"
#include "core/format.hpp"
#include "scenarios/schema.hpp"
#include "scenarios/yaml_input.hpp"

namespace stc::scenario {
namespace {

constexpr const char* kFormat = "stc-model-1";

std::string num(double v) { return format_shortest(v); }

void emit_list(YAML::Emitter& e, const std::vector<double>& v) {
  e << YAML::Flow << YAML::BeginSeq;
  for (double x : v) e << num(x);
  e << YAML::EndSeq;
}

constexpr double kInf = std::numeric_limits<double>::infinity();

std::vector<Field> model_fields() {
  return {
      {"format", "string", "", std::string("required: the format and its version, '") + kFormat + "'"},
      {"sample_time_s", "number", "", "required: the sample time the model runs at, s", 1e-9, 10.0, "0 < sample_time_s <= 10"},
      {"input", "map", "", "required: the input signal"},
      {"input.name", "string", "\"\"", "e.g. phi_meas, p_bp, p_bp_over_p0 (`stc identify --input`)"},
      {"input.unit", "string", "\"\"", "its unit"},
      {"output", "map", "", "required: the output signal"},
      {"output.name", "string", "\"\"", "e.g. x_meas, x_le (`stc identify --output`)"},
      {"output.unit", "string", "\"\"", "its unit"},
      {"static", "map", "", "required: the static map u_NL = c0 + c1 v + c2 v^2 + ..."},
      {"static.coefficients", "list of numbers", "", "required: c0, c1, ... (at least c0)"},
      {"static.input_range", "list of 2 numbers", "", "[min, max] of the input the map was fitted on, min <= max"},
      {"static.method", "string", "two_stage", "how the map was fitted (`stc identify --static-method`)"},
      {"inverse", "map", "", "required: the separately regressed inverse v = d0 + d1 u_NL + ..."},
      {"inverse.coefficients", "list of numbers", "", "required: d0, d1, ... (at least d0)"},
      {"dynamic", "map", "", "required: the linear-in-the-parameters dynamic part y(k) = sum coefficient * term"},
      {"dynamic.type", "arx | narx", "", "required"},
      {"dynamic.na", "integer", "2", "arx: output lags", 0, 100, "0 <= na <= 100"},
      {"dynamic.nb", "integer", "2", "arx: input lags", 1, 100, "1 <= nb <= 100"},
      {"dynamic.nk", "integer", "1", "arx: input delay, samples", 0, 1000, "0 <= nk <= 1000"},
      {"dynamic.terms", "list of terms", "", "required: y(k-i), u(k-j) and their products, e.g. [y(k-1), u(k-1)]"},
      {"dynamic.coefficients", "list of numbers", "", "required: one per term"},
      {"dynamic.ci95", "list of numbers", "", "the coefficients' 95 % half-widths, one per coefficient"},
      {"dynamic.dominant_pole", "number", "0", "arx: the largest pole magnitude (for the record)"},
      {"dynamic.dc_gain", "number", "0", "arx: the static gain (for the record)"},
      {"provenance", "map", "", "where the model came from (every key optional)"},
      {"provenance.data", "list of {path, hash}", "", "the estimation files and their FNV-1a 64-bit hashes"},
      {"provenance.validation_data", "list of {path, hash}", "", "the validation files"},
      {"provenance.output_source", "string", "\"\"", "the dataset the output was taken from"},
      {"provenance.t_start_s", "number", "0", "the window's start, s"},
      {"provenance.t_end_s", "number", "0", "the window's end, s (0: the end of the data)"},
      {"provenance.samples", "integer", "0", "the samples fitted", 0, 9.0e15, "samples >= 0"},
      {"provenance.metrics", "map", "", "named metrics {horizon (1 one-step, 0 free run), samples, e_rms, bias, fit_percent}", -kInf, kInf, "", true},
      {"provenance.stc_version", "string", "\"\"", "the stc that wrote it"},
      {"provenance.git_revision", "string", "\"\"", "its git revision"},
  };
}

/// The `input` and `output` maps (both required): each signal's name and unit, "" when absent.
void read_signals(const YamlNode& root, ModelFile& m) {
  for (const char* k : {"input", "output"}) {
    const YamlNode n = root.child(k);
    (std::string(k) == "input" ? m.input : m.output) = n.text("name", "");
    (std::string(k) == "input" ? m.input_unit : m.output_unit) = n.text("unit", "");
  }
}

/// The `static` map: the polynomial's coefficients (at least c0), the optional [min, max] it was fitted on, the
/// method.
void read_static(const YamlNode& st, ModelFile& m) {
  m.static_coefficients = st.numbers("coefficients");
  if (m.static_coefficients.empty()) st.fail("coefficients", "is empty; expected at least c0");
  if (st.has("input_range")) {
    const auto r = st.numbers("input_range");
    if (r.size() != 2 || !(r[0] <= r[1])) st.fail("input_range", "expected [min, max] with min <= max");
    m.static_input_min = r[0];
    m.static_input_max = r[1];
  }
  m.static_method = st.text("method", "two_stage");
}

/// The `inverse` map: the separately regressed inverse polynomial's coefficients (at least d0).
void read_inverse(const YamlNode& inv, ModelFile& m) {
  m.inverse_coefficients = inv.numbers("coefficients");
  if (m.inverse_coefficients.empty()) inv.fail("coefficients", "is empty; expected at least d0");
}

/// `dynamic.terms`, required: each entry parsed onto `terms_out`; a bad one is a YamlError located at that entry.
void read_terms(const YamlNode& dyn, const std::string& path, std::vector<control::Term>& terms_out) {
  if (!dyn.has("terms") || !dyn.node()["terms"].IsSequence())
    dyn.fail("terms", "expected a list of terms such as y(k-1)");
  const YAML::Node terms = dyn.node()["terms"];
  for (std::size_t i = 0; i < terms.size(); ++i) {
    try {
      if (!terms[i].IsScalar()) throw InputError("terms", "expected a term such as y(k-1)");
      terms_out.push_back(control::parse_term(terms[i].Scalar()));
    } catch (const InputError& e) {
      throw YamlError(path, terms[i].Mark(), "dynamic.terms[" + std::to_string(i) + "]", e.message());
    }
  }
}

/// The `dynamic` map: arx (with its orders, which its terms must be) or narx (no orders), the terms with one
/// coefficient each (and, when given, one 95 % half-width each), the dominant pole and DC gain (0 when absent).
void read_dynamic(const YamlNode& dyn, const std::string& path, ModelFile& m) {
  m.dynamic_type = dyn.choice("type");
  if (m.dynamic_type == "arx") m.orders = {dyn.integer("na", 2), dyn.integer("nb", 2), dyn.integer("nk", 1)};
  for (const char* k : {"na", "nb", "nk"})
    if (m.dynamic_type != "arx" && dyn.has(k)) dyn.fail(k, "applies to type arx only (a narx model has its terms)");
  read_terms(dyn, path, m.terms);
  if (m.dynamic_type == "arx") {
    const std::string want = control::format_terms(control::arx_terms(m.orders));
    if (control::format_terms(m.terms) != want)
      dyn.fail("terms", "'" + control::format_terms(m.terms) + "' are not the terms of ARX(" +
                            std::to_string(m.orders.na) + ", " + std::to_string(m.orders.nb) + ", " +
                            std::to_string(m.orders.nk) + "); expected " + want);
  }
  m.coefficients = dyn.numbers("coefficients");
  if (m.coefficients.size() != m.terms.size() || m.terms.empty())
    dyn.fail("coefficients", std::to_string(m.coefficients.size()) + " coefficients for " +
                                 std::to_string(m.terms.size()) + " terms; expected one per term");
  if (dyn.has("ci95")) {
    m.ci95 = dyn.numbers("ci95");
    if (m.ci95.size() != m.coefficients.size()) dyn.fail("ci95", "expected one half-width per coefficient");
  }
  m.dominant_pole = dyn.number("dominant_pole", 0.0);
  m.dc_gain = dyn.number("dc_gain", 0.0);
}

/// `provenance.data` and `provenance.validation_data`, each optional: lists of {path, hash}.
void read_data_files(const YamlNode& pv, const std::string& path, ModelFile& m) {
  for (const char* key : {"data", "validation_data"}) {
    if (!pv.has(key)) continue;
    const YAML::Node l = pv.node()[key];
    if (!l.IsSequence()) pv.fail(key, "expected a list of {path, hash}");
    for (std::size_t i = 0; i < l.size(); ++i) {
      const YamlNode f(path, l[i], pv.path() + "." + key + "[" + std::to_string(i) + "]");
      f.only_keys({"path", "hash"});
      (std::string(key) == "data" ? m.data : m.validation_data)
          .emplace_back(f.text("path", ""), f.text("hash", ""));
    }
  }
}

/// `provenance.metrics`, optional: a map of named metrics, appended to m.metrics in the file's order.
void read_metrics(const YamlNode& pv, ModelFile& m) {
  if (!pv.has("metrics")) return;
  const YamlNode mt = pv.child("metrics");
  for (const auto& kv : mt.node()) {
    if (!kv.first.IsScalar()) mt.fail_at(kv.first, mt.path(), "expected a plain key");
    const std::string name = kv.first.Scalar();
    const YamlNode e = mt.child(name);
    e.only_keys({"horizon", "samples", "e_rms", "bias", "fit_percent"});
    ModelMetrics mm;
    mm.name = name;
    mm.metrics.horizon = static_cast<std::size_t>(e.integer("horizon", 1));
    mm.metrics.samples = static_cast<std::size_t>(e.integer("samples", 0));
    mm.metrics.e_rms = e.number("e_rms");
    mm.metrics.bias = e.number("bias", 0.0);
    mm.metrics.fit_percent = e.number("fit_percent", 0.0);
    m.metrics.push_back(mm);
  }
}

/// The `provenance` map: the data files and their hashes, the output's source, the window, the build, the
/// metrics; every field optional.
void read_provenance(const YamlNode& pv, const std::string& path, ModelFile& m) {
  read_data_files(pv, path, m);
  m.output_source = pv.text("output_source", "");
  m.t_start_s = pv.number("t_start_s", 0.0);
  m.t_end_s = pv.number("t_end_s", 0.0);
  m.samples = static_cast<std::size_t>(pv.integer("samples", 0));
  m.stc_version = pv.text("stc_version", "");
  m.git_revision = pv.text("git_revision", "");
  read_metrics(pv, m);
}

}  // namespace

const Schema& model_schema() {
  static const Schema schema("MODEL.yaml", model_fields());
  return schema;
}

std::string file_hash(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("data", "cannot open '" + path + "'");
  std::uint64_t h = 0xcbf29ce484222325ULL;
  char buf[65536];
  while (in) {
    in.read(buf, sizeof buf);
    for (std::streamsize i = 0; i < in.gcount(); ++i) {
      h ^= static_cast<unsigned char>(buf[i]);
      h *= 0x100000001b3ULL;
    }
  }
  char out[32];
  std::snprintf(out, sizeof out, "fnv1a64:%016llx", static_cast<unsigned long long>(h));
  return out;
}

void write_model_file(const std::string& path, const ModelFile& m) {
  YAML::Emitter e;
  e << YAML::BeginMap;
  e << YAML::Key << "format" << YAML::Value << kFormat;
  e << YAML::Key << "sample_time_s" << YAML::Value << num(m.sample_time_s);
  e << YAML::Key << "input" << YAML::Value << YAML::BeginMap << YAML::Key << "name" << YAML::Value << m.input
    << YAML::Key << "unit" << YAML::Value << m.input_unit << YAML::EndMap;
  e << YAML::Key << "output" << YAML::Value << YAML::BeginMap << YAML::Key << "name" << YAML::Value << m.output
    << YAML::Key << "unit" << YAML::Value << m.output_unit << YAML::EndMap;
  e << YAML::Key << "static" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "coefficients" << YAML::Comment("u_NL = c0 + c1 v + c2 v^2 + ...") << YAML::Value;
  emit_list(e, m.static_coefficients);
  e << YAML::Key << "input_range" << YAML::Value;
  emit_list(e, {m.static_input_min, m.static_input_max});
  e << YAML::Key << "method" << YAML::Value << m.static_method;
  e << YAML::EndMap;
  e << YAML::Key << "inverse" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "coefficients" << YAML::Comment("v = d0 + d1 u_NL + d2 u_NL^2 + ... (regressed separately)")
    << YAML::Value;
  emit_list(e, m.inverse_coefficients);
  e << YAML::EndMap;
  e << YAML::Key << "dynamic" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "type" << YAML::Value << m.dynamic_type;
  if (m.dynamic_type == "arx") {
    e << YAML::Key << "na" << YAML::Value << m.orders.na << YAML::Key << "nb" << YAML::Value << m.orders.nb
      << YAML::Key << "nk" << YAML::Value << m.orders.nk;
  }
  e << YAML::Key << "terms" << YAML::Comment("y(k) = sum of coefficient * term; y output, u = u_NL") << YAML::Value
    << YAML::Flow << YAML::BeginSeq;
  for (const auto& t : m.terms) e << t.name();
  e << YAML::EndSeq;
  e << YAML::Key << "coefficients" << YAML::Value;
  emit_list(e, m.coefficients);
  if (!m.ci95.empty()) {
    e << YAML::Key << "ci95" << YAML::Comment("95 % half-widths") << YAML::Value;
    emit_list(e, m.ci95);
  }
  e << YAML::Key << "dominant_pole" << YAML::Value << num(m.dominant_pole);
  e << YAML::Key << "dc_gain" << YAML::Value << num(m.dc_gain);
  e << YAML::EndMap;
  e << YAML::Key << "provenance" << YAML::Value << YAML::BeginMap;
  auto files = [&](const char* key, const std::vector<std::pair<std::string, std::string>>& v) {
    e << YAML::Key << key << YAML::Value << YAML::BeginSeq;
    for (const auto& [p, h] : v)
      e << YAML::BeginMap << YAML::Key << "path" << YAML::Value << p << YAML::Key << "hash" << YAML::Value << h
        << YAML::EndMap;
    e << YAML::EndSeq;
  };
  files("data", m.data);
  files("validation_data", m.validation_data);
  e << YAML::Key << "output_source" << YAML::Value << m.output_source;
  e << YAML::Key << "t_start_s" << YAML::Value << num(m.t_start_s);
  e << YAML::Key << "t_end_s" << YAML::Value << num(m.t_end_s);
  e << YAML::Key << "samples" << YAML::Value << m.samples;
  e << YAML::Key << "metrics" << YAML::Comment("horizon: 1 one-step, 0 free run (simulation)") << YAML::Value
    << YAML::BeginMap;
  for (const auto& mm : m.metrics) {
    e << YAML::Key << mm.name << YAML::Value << YAML::Flow << YAML::BeginMap;
    e << YAML::Key << "horizon" << YAML::Value << mm.metrics.horizon;
    e << YAML::Key << "samples" << YAML::Value << mm.metrics.samples;
    e << YAML::Key << "e_rms" << YAML::Value << num(mm.metrics.e_rms);
    e << YAML::Key << "bias" << YAML::Value << num(mm.metrics.bias);
    e << YAML::Key << "fit_percent" << YAML::Value << num(mm.metrics.fit_percent);
    e << YAML::EndMap;
  }
  e << YAML::EndMap;
  e << YAML::Key << "stc_version" << YAML::Value << m.stc_version;
  e << YAML::Key << "git_revision" << YAML::Value << m.git_revision;
  e << YAML::EndMap;
  e << YAML::EndMap;
  AtomicFile out(path);
  out.stream() << "# stc identification model (stc identify): a Hammerstein model u_NL = static(v), y = dynamic(u_NL)\n"
               << e.c_str() << "\n";
  out.commit();
}

ModelFile read_model_file(const std::string& path) {
  const YamlNode root = YamlNode::load_file(path, &model_schema(), "model");
  if (root.text("format", "") != kFormat) root.fail("format", std::string("expected '") + kFormat + "'");
  ModelFile m;
  m.sample_time_s = root.number("sample_time_s");
  read_signals(root, m);
  read_static(root.child("static"), m);
  read_inverse(root.child("inverse"), m);
  read_dynamic(root.child("dynamic"), path, m);
  if (root.has("provenance")) read_provenance(root.child("provenance"), path, m);
  return m;
}

control::HammersteinModel hammerstein(const ModelFile& m) {
  return control::HammersteinModel(control::StaticPolynomial(m.static_coefficients),
                                   control::StaticPolynomial(m.inverse_coefficients),
                                   control::NarxModel(m.terms, m.coefficients));
}

}  // namespace stc::scenario
