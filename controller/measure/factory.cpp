// The method names and their defaults.
#include "controller/measure/le_estimator.hpp"
#include "controller/measure/template_estimator.hpp"
#include "core/error.hpp"

namespace stc::control {

const std::vector<std::string>& estimator_names() {
  static const std::vector<std::string> names = {
      "p_sum", "rise_25", "rise_50", "rise_75", "ratio_125", "ratio_150", "ratio_175",
      "psd_25", "psd_50", "psd_75", "p_bp", "sigma"};
  return names;
}

std::unique_ptr<LeEstimator> make_estimator(std::string_view name, const MeasureConfig& c, const Tare* tare) {
  auto ratio = [&](double pr) -> std::unique_ptr<LeEstimator> {
    if (!tare) throw InputError("tare", "the pressure-ratio method needs a tare; expected a tare window");
    return std::make_unique<RatioEstimator>(c, RatioParams{pr}, *tare);
  };
  auto rise = [&](double xi) { return std::make_unique<RiseEstimator>(c, RiseParams{xi}); };
  auto psd = [&](double xi) {
    PsdParams p;
    p.xi = xi;
    return std::make_unique<PsdEstimator>(c, p);
  };
  if (name == "ratio_125") return ratio(1.25);
  if (name == "ratio_150") return ratio(1.5);
  if (name == "ratio_175") return ratio(1.75);
  if (name == "rise_25") return rise(0.25);
  if (name == "rise_50") return rise(0.5);
  if (name == "rise_75") return rise(0.75);
  if (name == "sigma") return std::make_unique<SigmaEstimator>(c, SigmaParams{});
  if (name == "psd_25") return psd(0.25);
  if (name == "psd_50") return psd(0.5);
  if (name == "psd_75") return psd(0.75);
  if (name == "p_sum")
    return std::make_unique<PolynomialEstimator>("p_sum", c, c.p_sum,
                                                 PolynomialEstimator::Input::pressure_sum);
  if (name == "p_bp")
    return std::make_unique<PolynomialEstimator>("p_bp", c, c.p_bp,
                                                 PolynomialEstimator::Input::back_pressure);
  if (name == "template") return std::make_unique<TemplateEstimator>(c, c.le_template, tare);
  std::string list = "template";
  for (const auto& n : estimator_names()) list += ", " + n;
  throw InputError("method", "'" + std::string(name) + "' is unknown; expected all or one of " + list);
}

}  // namespace stc::control
