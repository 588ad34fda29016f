#pragma once
// MODEL.yaml: an identified Hammerstein model as `stc identify` writes it and a controller file will load it —
// the static polynomial and its separately regressed inverse (ascending coefficients), the ARX/NARX terms and
// coefficients (with their 95 % half-intervals), the sample time, and the fit's provenance (data files with
// their FNV-1a 64-bit hashes, the window used, orders, metrics with their horizons, the build). Reading
// validates the schema: unknown keys, wrong types, term syntax and size mismatches are located errors
// (file:line:column, key path).
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "controller/sysid/hammerstein.hpp"
#include "controller/sysid/metrics.hpp"
#include "scenarios/schema.hpp"

namespace stc::scenario {

struct ModelMetrics {
  std::string name;  ///< e.g. "estimation_one_step", "validation_simulation"
  control::PredictionMetrics metrics;
};

struct ModelFile {
  double sample_time_s = 1e-3;
  std::string input = "phi_meas", input_unit = "deg";
  std::string output = "x_meas", output_unit = "in";
  std::vector<double> static_coefficients = {0.0, 1.0};   ///< u_NL = Σ c_i v^i
  std::vector<double> inverse_coefficients = {0.0, 1.0};  ///< v ≈ Σ d_i u_NL^i
  double static_input_min = 0.0, static_input_max = 0.0;   ///< the range the maps were fitted on
  std::string dynamic_type = "arx";  ///< arx | narx
  control::ArxOrders orders{2, 2, 1};  ///< arx only
  std::vector<control::Term> terms;
  std::vector<double> coefficients;
  std::vector<double> ci95;  ///< empty or one per coefficient
  // Provenance.
  std::vector<std::pair<std::string, std::string>> data;  ///< (path, "fnv1a64:0123…")
  std::vector<std::pair<std::string, std::string>> validation_data;
  std::string output_source;  ///< where the output came from (e.g. "truth/x_le_in")
  double t_start_s = 0.0, t_end_s = 0.0;
  std::size_t samples = 0;
  std::string static_method = "two_stage";
  std::vector<ModelMetrics> metrics;
  double dominant_pole = 0.0, dc_gain = 0.0;
  std::string stc_version, git_revision;
};

/// MODEL.yaml's keys (`stc schema model`).
const Schema& model_schema();
/// Writes `m` (overwrites). Throws std::runtime_error when the file cannot be written.
void write_model_file(const std::string& path, const ModelFile& m);
/// Reads and validates; InputError (YamlError) on bad content, InputError("model", …) when unreadable.
ModelFile read_model_file(const std::string& path);
/// The model itself.
control::HammersteinModel hammerstein(const ModelFile& m);
/// FNV-1a 64-bit hash of a file's bytes, "fnv1a64:%016x".
std::string file_hash(const std::string& path);

}  // namespace stc::scenario
