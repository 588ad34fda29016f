// `stc gas isentropic|normal-shock|fanno|reynolds`: the gas-dynamics functions of sim/gas on the command line.
// Each relation takes the Mach number or exactly one of its inverse quantities (with --branch where two
// Mach numbers share the value) and prints every quantity of the relation.
#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "app/report.hpp"
#include "core/error.hpp"
#include "core/units.hpp"
#include "sim/gas/checks.hpp"
#include "sim/gas/fanno.hpp"
#include "sim/gas/isentropic.hpp"
#include "sim/gas/normal_shock.hpp"
#include "sim/gas/reynolds.hpp"

namespace stc::app {
namespace {

using sim::gas::Branch;

/// The inputs of one relation: the Mach number or one inverse quantity, γ, the branch, --json.
struct RelationArgs {
  struct Input {
    std::string param;  // snake_case, as in the JSON keys
    double value = 0.0;
    CLI::Option* opt = nullptr;
  };
  std::vector<Input> inputs;
  double gamma = sim::gas::kGammaAir;
  std::string branch = "supersonic";
  bool json = false;

  /// The one input given; an InputError if none or several.
  const Input& given() const {
    const Input* found = nullptr;
    std::string all;
    for (const auto& in : inputs) {
      all += (all.empty() ? "--" : ", --") + dashed(in.param);
      if (in.opt->count() > 0) found = &in;
    }
    if (found == nullptr) throw InputError(inputs.front().param, "missing; give one of " + all);
    return *found;
  }
  Branch which() const { return branch == "subsonic" ? Branch::subsonic : Branch::supersonic; }

  static std::string dashed(std::string s) {
    for (char& c : s)
      if (c == '_') c = '-';
    return s;
  }
};

/// Registers the options of a relation on `cmd`; the inputs exclude one another.
std::shared_ptr<RelationArgs> add_relation_options(CLI::App* cmd, const std::vector<std::pair<std::string, std::string>>& inputs,
                                                   bool with_branch) {
  auto args = std::make_shared<RelationArgs>();
  args->inputs.reserve(inputs.size());
  for (const auto& [param, help] : inputs) args->inputs.push_back({param, 0.0, nullptr});
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    auto& in = args->inputs[i];
    in.opt = cmd->add_option("--" + RelationArgs::dashed(in.param), in.value, inputs[i].second);
  }
  for (auto& a : args->inputs)
    for (auto& b : args->inputs)
      if (&a != &b) a.opt->excludes(b.opt);
  cmd->add_option("--gamma", args->gamma, "ratio of specific heats, 1 < gamma <= 1.7")
      ->capture_default_str();
  if (with_branch)
    cmd->add_option("--branch", args->branch,
                    "which Mach number when two share the value (for the inverse inputs)")
        ->check(CLI::IsMember({"subsonic", "supersonic"}))
        ->capture_default_str();
  cmd->add_flag("--json", args->json, "print one JSON object");
  return args;
}

void print(const Report& r, bool json) { r.print(std::cout, json); }

/// One input of a relation: the Mach number itself (to_mach null) or a quantity it is found from.
struct RelationInput {
  const char* param;
  const char* help;
  double (*to_mach)(double value, Branch branch, double gamma);
};

/// A relation of sim/gas: its inputs (the first is the Mach number, checked by check_mach) and the quantities
/// it prints after the Mach number and γ.
struct Relation {
  const char* name;
  const char* help;
  bool branch;  ///< some inverse inputs have two Mach numbers: --branch picks one
  void (*check_mach)(double mach);
  std::vector<RelationInput> inputs;
  void (*outputs)(Report& r, double mach, double gamma);
};

void add_relation(CLI::App& gas, const Relation& rel) {
  auto* cmd = gas.add_subcommand(rel.name, rel.help);
  std::vector<std::pair<std::string, std::string>> names;
  for (const auto& in : rel.inputs) names.emplace_back(in.param, in.help);
  auto args = add_relation_options(cmd, names, rel.branch);
  cmd->callback([args, rel] {
    const auto& in = args->given();
    const double gm = args->gamma;
    sim::gas::require_gamma(gm);
    double m = in.value;
    for (const auto& ri : rel.inputs)
      if (in.param == ri.param) {
        if (ri.to_mach)
          m = ri.to_mach(in.value, args->which(), gm);
        else
          rel.check_mach(m);
      }
    Report r;
    r.add("mach", m);
    r.add("gamma", gm);
    rel.outputs(r, m, gm);
    print(r, args->json);
  });
}

namespace g = sim::gas;

const Relation kIsentropic{
    "isentropic", "isentropic relations: p/p0, T/T0, rho/rho0, A/A*", true, &g::require_mach,
    {{"mach", "Mach number, 0 < M <= 100", nullptr},
     {"p_p0", "static/total pressure, in (0, 1]", [](double v, Branch, double gm) { return g::mach_from_p_p0(v, gm); }},
     {"t_t0", "static/total temperature, in (0, 1]", [](double v, Branch, double gm) { return g::mach_from_t_t0(v, gm); }},
     {"rho_rho0", "static/total density, in (0, 1]", [](double v, Branch, double gm) { return g::mach_from_rho_rho0(v, gm); }},
     {"a_astar", "area ratio A/A* >= 1 (with --branch)", [](double v, Branch b, double gm) { return g::mach_from_a_astar(v, b, gm); }}},
    [](Report& r, double m, double gm) {
      r.add("p_p0", g::p_p0(m, gm));
      r.add("t_t0", g::t_t0(m, gm));
      r.add("rho_rho0", g::rho_rho0(m, gm));
      r.add("a_astar", g::a_astar(m, gm));
      r.add("mass_flow_parameter", g::mass_flow_parameter(m, gm));
    }};

const Relation kNormalShock{
    "normal-shock", "normal shock: M2, p2/p1, T2/T1, rho2/rho1, p02/p01", false, &g::require_supersonic,
    {{"mach", "upstream Mach number, 1 < M <= 100", nullptr},
     {"m2", "downstream Mach number", [](double v, Branch, double gm) { return g::mach1_from_m2(v, gm); }},
     {"p2_p1", "static pressure ratio > 1", [](double v, Branch, double gm) { return g::mach1_from_p2_p1(v, gm); }},
     {"t2_t1", "static temperature ratio > 1", [](double v, Branch, double gm) { return g::mach1_from_t2_t1(v, gm); }},
     {"rho2_rho1", "density ratio, 1 < r < (g+1)/(g-1)", [](double v, Branch, double gm) { return g::mach1_from_rho2_rho1(v, gm); }},
     {"p02_p01", "total pressure ratio, in (0, 1)", [](double v, Branch, double gm) { return g::mach1_from_p02_p01(v, gm); }}},
    [](Report& r, double m, double gm) {
      const auto s = g::normal_shock(m, gm);
      r.add("m2", s.m2);
      r.add("p2_p1", s.p2_p1);
      r.add("t2_t1", s.t2_t1);
      r.add("rho2_rho1", s.rho2_rho1);
      r.add("p02_p01", s.p02_p01);
    }};

const Relation kFanno{
    "fanno", "Fanno flow: 4fL*/D, p/p*, T/T*, rho/rho*, p0/p0*", true, &g::require_mach,
    {{"mach", "Mach number, 0 < M <= 100", nullptr},
     {"fanno_4fl_d", "4 f L*/D >= 0 (with --branch)", [](double v, Branch b, double gm) { return g::mach_from_fanno_4fl_d(v, b, gm); }},
     {"p_pstar", "static pressure / sonic static pressure", [](double v, Branch, double gm) { return g::mach_from_p_pstar(v, gm); }},
     {"t_tstar", "static temperature / sonic static temperature", [](double v, Branch, double gm) { return g::mach_from_t_tstar(v, gm); }},
     {"p0_p0star", "total pressure / sonic total pressure >= 1 (with --branch)", [](double v, Branch b, double gm) { return g::mach_from_p0_p0star(v, b, gm); }}},
    [](Report& r, double m, double gm) {
      const auto f = g::fanno(m, gm);
      r.add("fanno_4fl_d", f.fanno_4fl_d);
      r.add("p_pstar", f.p_pstar);
      r.add("t_tstar", f.t_tstar);
      r.add("rho_rhostar", f.rho_rhostar);
      r.add("p0_p0star", f.p0_p0star);
    }};

void add_reynolds(CLI::App& gas) {
  auto* cmd = gas.add_subcommand(
      "reynolds", "test-section unit Reynolds number (dissertation App A, gas constant 53.35 ft.lbf/(lbm.R))");
  struct Args {
    double p0_psia = 0, t0_R = 0, ps_psia = 0, gamma = sim::gas::kGammaAir;
    bool json = false;
    CLI::Option* ps = nullptr;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("--p0-psia", a->p0_psia, "total pressure (psia)")->required();
  cmd->add_option("--t0-R", a->t0_R, "total temperature (deg R)")->required();
  a->ps = cmd->add_option("--ps-psia", a->ps_psia,
                          "static pressure at station 1 (psia); default: isentropic at M 1.8");
  cmd->add_option("--gamma", a->gamma, "ratio of specific heats, 1 < gamma <= 1.7")->capture_default_str();
  cmd->add_flag("--json", a->json, "print one JSON object");
  cmd->callback([a] {
    const auto re = a->ps->count() ? g::unit_reynolds(a->p0_psia, a->t0_R, a->ps_psia, a->gamma)
                                   : g::unit_reynolds_isentropic(a->p0_psia, a->t0_R, 1.8, a->gamma);
    Report r;
    r.add("re_per_ft", re.re_per_ft);
    r.add("re_per_m", re.re_per_m);
    r.add("mach", re.mach);
    r.add("t_static_R", units::kelvin_to_rankine(re.t_K));
    r.add("velocity_m_s", re.velocity_m_s);
    r.add("rho_kg_m3", re.rho_kg_m3);
    r.add("mu_pa_s", re.mu_pa_s);
    print(r, a->json);
  });
}

}  // namespace

void add_gas_commands(CLI::App& app) {
  auto* gas = app.add_subcommand("gas", "gas-dynamics relations (gamma a parameter, default 1.4)");
  gas->require_subcommand(1);
  for (const Relation* rel : {&kIsentropic, &kNormalShock, &kFanno}) add_relation(*gas, *rel);
  add_reynolds(*gas);
}

}  // namespace stc::app
