// The YAML reader of scenarios/yaml_input.hpp: marks made 1-based as file:line:column, a missing key placed at its
// parent map, and with a schema each key's default, range and choices taken from its Field (a map declared open is
// handed on without the schema); duplicate and unknown keys refused.
#include "scenarios/yaml_input.hpp"

#include <yaml-cpp/eventhandler.h>

#include <climits>
#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>
#include <stdexcept>

#include "core/format.hpp"
#include "core/input_file.hpp"
#include "scenarios/schema.hpp"

namespace stc::scenario {

namespace {

std::string where(const std::string& file, const YAML::Mark& m) {
  if (m.is_null()) return file;
  return file + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
}

std::string fmt(double v) { return format_g(v, 10); }

std::string join(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& s : v) out += (out.empty() ? "" : ", ") + s;
  return out;
}

/// A plain scalar (no quotes, no tag): a number, an integer or a boolean is written plain, so that '"4.0"' or
/// `!!str 4.0` (a string by YAML's rules) is not read as a number.
bool plain(const YAML::Node& v) { return v.IsScalar() && v.Tag() == "?"; }

bool decode_number(const YAML::Node& v, double& x) {
  return plain(v) && YAML::convert<double>::decode(v, x) && std::isfinite(x);
}

/// Where each document of a YAML stream starts, and nothing else.
class DocumentStarts final : public YAML::EventHandler {
 public:
  std::vector<YAML::Mark> starts;
  void OnDocumentStart(const YAML::Mark& mark) override { starts.push_back(mark); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

/// Refuses a stream of more than one document. Not through YAML::LoadAll: yaml-cpp 0.7's LoadAll loops for ever,
/// taking memory, on a stray ',' where a document's first value belongs (its parser returns the same empty document
/// again and again without consuming the token); two documents at most are parsed here, and a second that starts
/// where the first did is that case.
void refuse_second_document(const std::string& text, const std::string& file) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  DocumentStarts docs;
  while (docs.starts.size() < 2 && parser.HandleNextDocument(docs)) {
  }
  if (docs.starts.size() < 2) return;
  const YAML::Mark& second = docs.starts[1];
  if (second.pos == docs.starts[0].pos)
    throw YamlError(file, second, "", "a token no YAML value starts with; expected a map of keys");
  throw YamlError(file, second, "", "a second YAML document; expected one");
}

/// yaml-cpp 0.7 ends a quoted scalar that runs to the end of the file without an error when a newline comes last
/// (docs/notes.md); without the final newlines its scanner reports "illegal EOF in scalar" at the scalar. So a text
/// with a quote is scanned once more without them, and only that error is taken from the second parse.
void refuse_open_quote(const std::string& text) {
  if (text.empty() || text.back() != '\n' || text.find_first_of("\"'") == std::string::npos) return;
  const std::size_t end = text.find_last_not_of("\r\n");
  try {
    (void)YAML::Load(text.substr(0, end == std::string::npos ? 0 : end + 1));
  } catch (const YAML::Exception& e) {
    if (e.msg == YAML::ErrorMsg::EOF_IN_SCALAR) throw;
  }
}

/// The most nodes a document may hold, aliases counted each time they are reached: a 1 MiB file holds fewer
/// than this, and an alias bomb (an anchor repeated inside anchors) is refused instead of walked for ever.
constexpr std::size_t kMaxNodes = 1'000'000;

/// Refuses explicit tags (`!!str`, `!foo`): every value of stc's formats has its type from its key, and a tag
/// would silently change it. Walks the tree with its own stack (no recursion: a deep nesting cannot overflow).
void check_tags(const YAML::Node& root, const std::string& file) {
  std::vector<YAML::Node> todo{root};
  std::size_t seen = 0;
  while (!todo.empty()) {
    const YAML::Node n = todo.back();
    todo.pop_back();
    if (++seen > kMaxNodes)
      throw YamlError(file, n.Mark(), "", "more than " + std::to_string(kMaxNodes) + " nodes (aliases counted)");
    const std::string& tag = n.Tag();
    if (!tag.empty() && tag != "?" && tag != "!")
      throw YamlError(file, n.Mark(), "", "the tag '" + tag + "' is not accepted; expected a plain value");
    if (n.IsMap()) {
      for (const auto& kv : n) {
        todo.push_back(kv.first);
        todo.push_back(kv.second);
      }
    } else if (n.IsSequence()) {
      for (const auto& e : n) todo.push_back(e);
    }
  }
}

}  // namespace

YamlError::YamlError(const std::string& file, const YAML::Mark& mark, const std::string& key_path,
                     const std::string& what)
    : InputError(key_path, where(file, mark) + ": " + (key_path.empty() ? "" : key_path + ": ") + what) {}

YamlNode YamlNode::parse(const std::string& text, const std::string& file, const Schema* schema) {
  if (text.size() > kYamlMaxBytes)
    throw YamlError(file, YAML::Mark(), "", std::to_string(text.size()) + " bytes; expected at most " +
                                                std::to_string(kYamlMaxBytes) + " bytes");
  YAML::Node doc;
  try {
    refuse_second_document(text, file);
    doc = YAML::Load(text);
    refuse_open_quote(text);
  } catch (const YAML::Exception& e) {
    throw YamlError(file, e.mark, "", e.msg);
  }
  check_tags(doc, file);
  YamlNode root(file, doc, "", schema);
  if (schema) {
    if (!doc.IsMap()) {
      YAML::Mark m = doc.Mark();
      if (m.is_null()) m = YAML::Mark();  // an empty file: line 1, column 1
      const auto keys = schema->children("");
      std::string some;
      for (std::size_t i = 0; i < keys.size() && i < 2; ++i) some += keys[i] + ", ";
      throw YamlError(file, m, "", "expected a map of " + schema->name() + " keys (" + some + "...), got " + describe(doc));
    }
    root.check_keys();
  }
  return root;
}

YamlNode YamlNode::load_file(const std::string& file, const Schema* schema, const std::string& param) {
  return parse(read_input_file(file, param, kYamlMaxBytes), file, schema);
}

std::string YamlNode::describe(const YAML::Node& v) {
  if (!v.IsDefined() || v.IsNull()) return "nothing";
  if (v.IsScalar()) return "'" + v.Scalar() + "'";
  return v.IsMap() ? "a map" : "a list";
}

bool YamlNode::has(const std::string& key) const {
  return node_.IsMap() && node_[key].IsDefined() && !node_[key].IsNull();
}

void YamlNode::fail_at(const YAML::Node& at, const std::string& key_path, const std::string& what) const {
  throw YamlError(file_, at.Mark(), key_path, what);
}

void YamlNode::fail_here(const std::string& what) const { fail_at(node_, path_, what); }

void YamlNode::fail(const std::string& key, const std::string& what) const {
  // Walk the path's keys and [indices] as far as the file has them; the error points at the deepest found.
  // reset() rebinds: a YAML::Node's operator= would write into the tree.
  YAML::Node at;
  at.reset(node_);
  std::size_t i = 0;
  while (i < key.size()) {
    const std::size_t j = std::min(key.find_first_of(".[", i), key.size());
    if (j > i) {
      const YAML::Node& map = at;
      const std::string k = key.substr(i, j - i);
      if (!map.IsMap() || !map[k].IsDefined() || map[k].IsNull()) break;
      at.reset(map[k]);
    }
    i = j;
    bool found = true;
    while (found && i < key.size() && key[i] == '[') {
      const std::size_t close = key.find(']', i);
      const std::string digits = close == std::string::npos ? "" : key.substr(i + 1, close - i - 1);
      const YAML::Node& list = at;
      found = !digits.empty() && digits.find_first_not_of("0123456789") == std::string::npos && list.IsSequence() &&
              digits.size() < 10 && std::stoul(digits) < list.size();
      if (found) {
        at.reset(list[std::stoul(digits)]);
        i = close + 1;
      }
    }
    if (!found) break;
    if (i < key.size() && key[i] == '.') ++i;
  }
  fail_at(at, sub(key), what);
}

YamlNode YamlNode::with_schema(const Schema* schema, const std::string& schema_path) const {
  YamlNode out = *this;
  out.schema_ = schema;
  out.schema_from_ = path_;
  out.schema_to_ = schema_path;
  return out;
}

std::string YamlNode::schema_key(const std::string& full_path) const {
  if (schema_from_.empty() && schema_to_.empty()) return full_path;
  if (full_path.compare(0, schema_from_.size(), schema_from_) != 0) return full_path;
  std::string rest = full_path.substr(schema_from_.size());
  if (schema_to_.empty() && !rest.empty() && rest[0] == '.') rest.erase(0, 1);
  if (schema_from_.empty() && !schema_to_.empty() && !rest.empty()) rest = "." + rest;
  return schema_to_ + rest;
}

const Field& YamlNode::field(const std::string& key) const {
  const Field* f = schema_->find(schema_key(sub(key)));
  if (!f) throw std::logic_error("the " + schema_->name() + " schema declares no key '" + schema_key(sub(key)) + "'");
  return *f;
}

YamlNode YamlNode::child(const std::string& key) const {
  if (!node_.IsMap()) fail_here("expected a map");
  if (!has(key)) fail(key, "missing; expected a map");
  const YAML::Node n = node_[key];
  if (!n.IsMap()) fail_at(n, sub(key), "expected a map, got " + describe(n));
  // An open map's keys belong to another reader: it gets the node without this schema.
  const bool open = schema_ && field(key).open;
  YamlNode out = *this;
  out.node_.reset(n);  // reset, not =: assigning a YAML::Node overwrites the node it refers to
  out.path_ = sub(key);
  if (open) out.schema_ = nullptr;
  if (schema_ && !open) out.check_keys();
  return out;
}

YamlNode YamlNode::entry(const std::string& key, std::size_t i) const {
  YamlNode e = *this;
  e.node_.reset(node_[key][i]);
  e.path_ = sub(key) + "[" + std::to_string(i) + "]";
  if (schema_ && e.node_.IsMap()) e.check_keys();
  return e;
}

std::vector<YamlNode> YamlNode::maps(const std::string& key, const std::string& expected) const {
  if (!has(key)) fail(key, "missing; expected a list of " + expected);
  const YAML::Node list = node_[key];
  if (!list.IsSequence() || list.size() == 0) fail(key, "expected a non-empty list of " + expected);
  std::vector<YamlNode> out;
  for (std::size_t i = 0; i < list.size(); ++i) {
    if (!list[i].IsMap()) fail_at(list[i], sub(key) + "[" + std::to_string(i) + "]", "expected a map " + expected + ", got " + describe(list[i]));
    out.push_back(entry(key, i));
  }
  return out;
}

double YamlNode::checked_number(const std::string& key, double lo, double hi, const std::string& range) const {
  const YAML::Node v = node_[key];
  double x = 0.0;
  if (!decode_number(v, x)) fail_at(v, sub(key), "expected a finite number, got " + describe(v));
  if (!(x >= lo && x <= hi)) fail_at(v, sub(key), fmt(x) + " is out of range; expected " + range);
  return x;
}

double YamlNode::number(const std::string& key) const {
  if (!schema_) {
    if (!has(key)) fail(key, "missing; expected a number");
    return checked_number(key, -INFINITY, INFINITY, "");
  }
  const Field& f = field(key);
  if (!has(key)) {
    if (const auto d = numeric_default(f)) return *d;
    fail(key, "missing; expected a number" + (f.range.empty() ? "" : ", " + f.range));
  }
  return checked_number(key, f.lo, f.hi, f.range);
}

double YamlNode::number(const std::string& key, double fallback) const {
  if (!has(key)) return fallback;
  if (!schema_) return checked_number(key, -INFINITY, INFINITY, "");
  const Field& f = field(key);
  return checked_number(key, f.lo, f.hi, f.range);
}

double YamlNode::number(const std::string& key, double fallback, double lo, double hi, const std::string& range) const {
  return has(key) ? checked_number(key, lo, hi, range) : fallback;
}

long long YamlNode::integer(const std::string& key, long long fallback) const {
  if (!has(key)) return fallback;
  const YAML::Node v = node_[key];
  long long x = 0;
  if (!plain(v) || !YAML::convert<long long>::decode(v, x))
    fail_at(v, sub(key), "expected an integer, got " + describe(v));
  double lo = INT_MIN, hi = INT_MAX;
  std::string range = std::to_string(INT_MIN) + " <= " + key + " <= " + std::to_string(INT_MAX);
  if (schema_) {
    const Field& f = field(key);
    lo = f.lo;
    hi = f.hi;
    range = f.range;
  }
  if (static_cast<double>(x) < lo || static_cast<double>(x) > hi)
    fail_at(v, sub(key), std::to_string(x) + " is out of range; expected " + range);
  return x;
}

long long YamlNode::integer(const std::string& key) const {
  if (!has(key)) {
    if (schema_)
      if (const auto d = numeric_default(field(key))) return static_cast<long long>(*d);
    fail(key, "missing; expected an integer");
  }
  return integer(key, 0);
}

bool YamlNode::boolean(const std::string& key, bool fallback) const {
  if (!has(key)) return fallback;
  const YAML::Node v = node_[key];
  bool b = false;
  if (!plain(v) || !YAML::convert<bool>::decode(v, b)) fail_at(v, sub(key), "expected true or false, got " + describe(v));
  return b;
}

bool YamlNode::boolean(const std::string& key) const {
  if (!has(key) && schema_) {
    const std::string& d = field(key).def;
    if (d == "true" || d == "false") return d == "true";
  }
  if (!has(key)) fail(key, "missing; expected true or false");
  return boolean(key, false);
}

std::string YamlNode::text(const std::string& key, const std::string& fallback) const {
  if (!has(key)) return fallback;
  const YAML::Node v = node_[key];
  if (!v.IsScalar()) fail_at(v, sub(key), "expected a string, got " + describe(v));
  return v.Scalar();
}

std::string YamlNode::text(const std::string& key) const {
  if (!has(key) && schema_ && field(key).def == "\"\"") return "";
  if (!has(key)) fail(key, "missing; expected a string");
  return text(key, "");
}

std::string YamlNode::choice(const std::string& key, const std::string& fallback,
                             const std::vector<std::string>& options) const {
  if (!has(key)) return fallback;
  const std::string s = text(key, fallback);
  for (const auto& o : options)
    if (o == s) return s;
  fail_at(node_[key], sub(key), "'" + s + "' is not one of " + join(options));
}

std::string YamlNode::choice(const std::string& key) const {
  const Field& f = field(key);
  const auto options = choice_options(f);
  if (!has(key)) {
    for (const auto& o : options)
      if (o == f.def) return o;
    if (!f.def.empty()) return "";  // a default the caller takes from elsewhere ("the calibration's")
    fail(key, "missing; expected one of " + join(options));
  }
  return choice(key, "", options);
}

std::vector<double> YamlNode::numbers(const std::string& key) const {
  if (!has(key)) fail(key, "missing; expected a list of numbers");
  const YAML::Node v = node_[key];
  if (!v.IsSequence()) fail_at(v, sub(key), "expected a list of numbers, got " + describe(v));
  std::vector<double> out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    double x = 0.0;
    if (!decode_number(v[i], x))
      fail_at(v[i], sub(key) + "[" + std::to_string(i) + "]", "expected a finite number, got " + describe(v[i]));
    out.push_back(x);
  }
  return out;
}

std::vector<double> YamlNode::numbers(const std::string& key, const std::vector<double>& fallback) const {
  return has(key) ? numbers(key) : fallback;
}

std::vector<std::pair<double, double>> YamlNode::pairs(const std::string& key, bool from_zero, double lo, double hi,
                                                       const std::string& range) const {
  const YAML::Node v = node_[key];
  if (!v.IsSequence() || v.size() == 0)
    fail_at(v.IsDefined() ? v : node_, sub(key), "expected a non-empty list of [t_s, value] pairs, got " + describe(v));
  std::vector<std::pair<double, double>> out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const std::string p = sub(key) + "[" + std::to_string(i) + "]";
    const YAML::Node e = v[i];
    if (!e.IsSequence() || e.size() != 2) fail_at(e, p, "expected a pair [t_s, value], got " + describe(e));
    double t = 0.0, x = 0.0;
    if (!decode_number(e[0], t)) fail_at(e[0], p, "expected a time in s, got " + describe(e[0]));
    if (!decode_number(e[1], x)) fail_at(e[1], p, "expected a finite number, got " + describe(e[1]));
    if (i == 0 && from_zero && t != 0.0) fail_at(e[0], p, "the first time must be 0, got " + fmt(t));
    if (t < 0.0 || (i > 0 && !(t > out.back().first)))
      fail_at(e[0], p, "times must increase; " + fmt(t) + " follows " + (i ? fmt(out.back().first) : std::string("0")));
    if (t > kMaxRunTime_s)
      fail_at(e[0], p, fmt(t) + " s is beyond any run; expected a time <= " + fmt(kMaxRunTime_s) + " s (duration_s's limit)");
    if (!(x >= lo && x <= hi)) fail_at(e[1], p, fmt(x) + " is out of range; expected " + range);
    out.emplace_back(t, x);
  }
  return out;
}

void YamlNode::only_keys(std::initializer_list<const char*> allowed) const {
  check_against(std::vector<std::string>(allowed.begin(), allowed.end()));
}

void YamlNode::check_keys() const { check_against(schema_->children(schema_key(path_))); }

void YamlNode::check_against(const std::vector<std::string>& allowed) const {
  if (!node_.IsMap()) fail_here("expected a map, got " + describe(node_));
  std::set<std::string> seen;
  for (const auto& kv : node_) {
    if (!kv.first.IsScalar()) fail_at(kv.first, path_, "expected a plain key");
    const std::string k = kv.first.Scalar();
    if (!seen.insert(k).second) fail_at(kv.first, sub(k), "duplicate key");
    bool ok = false;
    for (const auto& a : allowed) ok = ok || k == a;
    if (!ok) fail_at(kv.first, sub(k), "unknown key; expected one of " + join(allowed));
  }
}

}  // namespace stc::scenario
