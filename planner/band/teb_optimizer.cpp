// NLopt on the band: packing, the objective, the best-point guard.

#include "lookout/planner/band/teb_optimizer.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <optional>
#include <nlopt.hpp>
#include <stdexcept>

#include "lookout/planner/band/band_cache.hpp"
#include "lookout/sim/programmer_error.hpp"

namespace lookout::planner {

namespace {

struct NamedAlgorithm {
  const char* name;
  nlopt::algorithm algorithm;
};

// The gradient-based NLopt algorithms the band can use; bench/RESULTS.md
// compares them.
constexpr NamedAlgorithm kAlgorithms[] = {
    {"lbfgs", nlopt::LD_LBFGS}, {"tnewton", nlopt::LD_TNEWTON_PRECOND_RESTART},
    {"var2", nlopt::LD_VAR2},   {"mma", nlopt::LD_MMA},
    {"ccsaq", nlopt::LD_CCSAQ}, {"slsqp", nlopt::LD_SLSQP},
};

// The config's algorithm; validateTebConfig refuses a name not in the list
// (optimizerAlgorithmNames()), so one reaching here is a programmer's error.
nlopt::algorithm algorithmNamed(const std::string& name) {
  const auto found = std::find_if(std::begin(kAlgorithms), std::end(kAlgorithms),
                                  [&](const NamedAlgorithm& a) { return name == a.name; });
  LOOKOUT_CHECK(found != std::end(kAlgorithms),
                "optimizer.algorithm '" + name + "' is unknown: the config skipped validateTebConfig");
  return found->algorithm;
}

// Variables: x, y, yaw of poses 1 .. n-2, the last pose's yaw, then dt_0 .. dt_{n-2}.
int variableCount(const Band& band) { return 3 * (band.size() - 2) + 1 + (band.size() - 1); }

void pack(const Band& band, std::vector<double>& x) {
  const int n = band.size();
  x.resize(variableCount(band));
  int i = 0;
  for (int k = 1; k + 1 < n; ++k) {
    x[i++] = band.poses[k].x;
    x[i++] = band.poses[k].y;
    x[i++] = band.poses[k].yaw;
  }
  x[i++] = band.poses[n - 1].yaw;
  for (int k = 0; k + 1 < n; ++k) x[i++] = band.dts[k];
}

void unpack(const double* x, Band& band) {
  const int n = band.size();
  int i = 0;
  for (int k = 1; k + 1 < n; ++k) {
    band.poses[k].x = x[i++];
    band.poses[k].y = x[i++];
    band.poses[k].yaw = x[i++];
  }
  band.poses[n - 1].yaw = x[i++];
  for (int k = 0; k + 1 < n; ++k) band.dts[k] = x[i++];
  band.refreshTimes();
}

void packGradient(const BandGradient& g, int n, double* out) {
  int i = 0;
  for (int k = 1; k + 1 < n; ++k) {
    out[i++] = g.x[k];
    out[i++] = g.y[k];
    out[i++] = g.yaw[k];
  }
  out[i++] = g.yaw[n - 1];
  for (int k = 0; k + 1 < n; ++k) out[i++] = g.dt[k];
}

struct Objective {
  const TebOptimizer* optimizer;
  const PlanningScene* scene;
  Band band;  // the working copy NLopt's points are unpacked into
  BandCache cache;
  BandGradient grad;
  std::vector<double> best_x;
  double best_f = std::numeric_limits<double>::infinity();
  int evaluations = 0;
  bool non_finite = false;
  // The start (packed), and the cost there when the first evaluation was at
  // it: NLopt starts where it is told, so the cost before the solve is that
  // evaluation's, not one more.
  std::vector<double> start_x;
  std::optional<double> start_f;
  // Each term's cost at the best point so far (the solution's breakdown,
  // without evaluating it again).
  std::vector<TermCost> costs, best_costs;
};

double objective(unsigned n, const double* x, double* gradient, void* data) {
  Objective& o = *static_cast<Objective*>(data);
  ++o.evaluations;
  unpack(x, o.band);
  const double f = o.optimizer->evaluate(*o.scene, o.band, o.cache, o.grad, &o.costs);
  if (o.evaluations == 1 && o.start_x.size() == n && std::equal(x, x + n, o.start_x.begin())) o.start_f = f;
  if (!std::isfinite(f)) {
    o.non_finite = true;
    throw nlopt::forced_stop();
  }
  if (gradient != nullptr) {
    packGradient(o.grad, o.band.size(), gradient);
    for (unsigned i = 0; i < n; ++i) {
      if (!std::isfinite(gradient[i])) {
        o.non_finite = true;
        throw nlopt::forced_stop();
      }
    }
  }
  if (f < o.best_f) {
    o.best_f = f;
    o.best_x.assign(x, x + n);
    o.best_costs = o.costs;
  }
  return f;
}

const char* resultName(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS: return "success";
    case nlopt::STOPVAL_REACHED: return "stopval";
    case nlopt::FTOL_REACHED: return "ftol";
    case nlopt::XTOL_REACHED: return "xtol";
    case nlopt::MAXEVAL_REACHED: return "maxeval";
    case nlopt::MAXTIME_REACHED: return "maxtime";
    default: return "other";
  }
}

}  // namespace

const std::vector<std::string>& optimizerAlgorithmNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const NamedAlgorithm& a : kAlgorithms) out.emplace_back(a.name);
    return out;
  }();
  return names;
}

TebOptimizer::TebOptimizer(const OptimizerConfig& config, CostTerms terms)
    : config_(config), terms_(std::move(terms)), algorithm_(algorithmNamed(config.algorithm)) {}

double TebOptimizer::evaluate(const PlanningScene& scene, const Band& band, BandGradient& grad,
                              std::vector<TermCost>* costs) const {
  BandCache cache;
  return evaluate(scene, band, cache, grad, costs);
}

double TebOptimizer::evaluate(const PlanningScene& scene, const Band& band, BandCache& cache,
                              BandGradient& grad, std::vector<TermCost>* costs) const {
  grad.reset(band.size());
  cache.reset(scene, band);
  // Written in place, so that a vector kept across evaluations (the solve's)
  // reuses its names' storage.
  if (costs != nullptr) costs->resize(terms_.size());
  double total = 0.0;
  for (std::size_t i = 0; i < terms_.size(); ++i) {
    const double c = terms_[i]->evaluate(scene, band, cache, grad);
    total += c;
    if (costs != nullptr) {
      (*costs)[i].name = terms_[i]->name();
      (*costs)[i].cost = c;
    }
  }
  // t_k = dt_0 + ... + dt_{k-1}: d/d dt_j gets the sum of d/d t_k over k > j.
  double suffix = 0.0;
  for (int k = band.size() - 1; k >= 1; --k) {
    suffix += grad.t[k];
    grad.dt[k - 1] += suffix;
  }
  return total;
}

OptimizerResult TebOptimizer::optimize(const PlanningScene& scene, double dt_min, double dt_max,
                                       Band& band) const {
  OptimizerResult result;
  if (band.size() < 2 || !band.finite()) {
    result.status = "bad band";
    return result;
  }
  for (double& dt : band.dts) dt = std::clamp(dt, dt_min, dt_max);
  band.refreshTimes();
  Objective o{this, &scene, band, {}, {}, {}, std::numeric_limits<double>::infinity(), 0, false, {}, {}, {}, {}};
  std::vector<double> x;
  pack(band, x);
  o.start_x = x;
  const unsigned n = static_cast<unsigned>(x.size());

  nlopt::opt opt(static_cast<nlopt::algorithm>(algorithm_), n);
  std::vector<double> lower(n, -HUGE_VAL);
  std::vector<double> upper(n, HUGE_VAL);
  for (int k = 0; k + 1 < band.size(); ++k) {
    lower[n - 1 - k] = dt_min;
    upper[n - 1 - k] = dt_max;
  }
  opt.set_lower_bounds(lower);
  opt.set_upper_bounds(upper);
  opt.set_min_objective(objective, &o);
  opt.set_maxeval(config_.max_evaluations);
  opt.set_ftol_rel(config_.ftol_rel);
  opt.set_xtol_rel(config_.xtol_rel);
  if (config_.max_time_ms > 0.0) opt.set_maxtime(config_.max_time_ms * 1e-3);
  if (config_.algorithm == "lbfgs") opt.set_vector_storage(static_cast<unsigned>(config_.lbfgs_storage));

  double f = 0.0;
  try {
    result.status = resultName(opt.optimize(x, f));
    result.ok = true;
  } catch (const nlopt::roundoff_limited&) {
    result.status = "roundoff_limited";  // as far as precision allows: keep the best point
    result.ok = true;
  } catch (const nlopt::forced_stop&) {
    result.status = o.non_finite ? "non-finite cost" : "forced stop";
  } catch (const std::exception& e) {
    result.status = e.what();
  }
  result.evaluations = o.evaluations;
  BandGradient grad;
  const Band start = o.start_f ? Band{} : band;  // kept only when its cost is still to be worked out
  const bool best = o.best_x.size() == n && std::isfinite(o.best_f);
  if (best) unpack(o.best_x.data(), band);
  if (!band.finite()) result.ok = false;
  // The costs at the start and at the solution are those of evaluations the
  // solve made (each evaluation is a function of the band alone, so
  // evaluating again would give the same bits); worked out here only when
  // the solve did not make them.
  result.initial_cost = o.start_f ? *o.start_f : evaluate(scene, start, grad);
  if (best) {
    result.cost = o.best_f;
    result.costs = o.best_costs;
  } else {
    result.cost = evaluate(scene, band, grad, &result.costs);
  }
  if (!std::isfinite(result.cost)) result.ok = false;
  return result;
}

}  // namespace lookout::planner
