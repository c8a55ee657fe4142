#include "Fit.hpp"

#include "NessSunSchema.hpp"
#include "io/FlowCurveTable.hpp"

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <tuple>

namespace demShear {

using suspension::NessSunCoefficients;

std::vector<FlowPoint> readFlowCurve(const std::string& path, bool onePerPoint) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> head;
  {
    std::stringstream s(line);
    std::string h;
    while (std::getline(s, h, ',')) head.push_back(h);
  }
  auto col = [&](const std::string& name) {
    for (std::size_t k = 0; k < head.size(); ++k)
      if (head[k] == name) return k;
    throw std::runtime_error(path + ": no column " + name);
  };
  using flowCurve::name;
  const std::size_t cPhi = col(name(flowCurve::Phi)), cG = col(name(flowCurve::GammaDotHat)),
                    cE = col(name(flowCurve::EtaHat)), cS = col(name(flowCurve::SigmaXY)),
                    cSe = col(name(flowCurve::SigmaXYErr)), cP = col(name(flowCurve::P)),
                    cPe = col(name(flowCurve::PErr)), cF = col(name(flowCurve::SigmaXYFluid)),
                    cC = col(name(flowCurve::SigmaXYContact));
  // the normal stress ratios: all four columns or none (older tables)
  const auto has = [&](flowCurve::Col c) {
    for (const std::string& h : head)
      if (h == name(c)) return true;
    return false;
  };
  const bool hasRatios = has(flowCurve::Lambda2) || has(flowCurve::Lambda3);
  const std::size_t cL2 = hasRatios ? col(name(flowCurve::Lambda2)) : 0,
                    cL2e = hasRatios ? col(name(flowCurve::Lambda2Err)) : 0,
                    cL3 = hasRatios ? col(name(flowCurve::Lambda3)) : 0,
                    cL3e = hasRatios ? col(name(flowCurve::Lambda3Err)) : 0;
  std::vector<FlowPoint> out;
  std::map<std::tuple<double, double, double>, int> rowOf;  // state point -> its line
  int lineNo = 1;
  while (std::getline(in, line)) {
    ++lineNo;
    if (line.empty()) continue;
    std::vector<double> v;
    std::stringstream s(line);
    std::string f;
    while (std::getline(s, f, ',')) {
      try {
        v.push_back(f.empty() ? std::nan("") : std::stod(f));
      } catch (const std::exception&) {
        throw std::runtime_error(path + ":" + std::to_string(lineNo) + ": not a number: " + f);
      }
    }
    if (v.size() < head.size()) throw std::runtime_error(path + ":" + std::to_string(lineNo) + ": too few columns");
    // what a fit or a comparison needs of a row: a state point and finite stresses
    auto need = [&](std::size_t c, bool ok, const char* rule) {
      if (!ok)
        throw std::runtime_error(path + ":" + std::to_string(lineNo) + ": column " + head[c] + " " + rule + ", got " +
                                 std::to_string(v[c]));
    };
    need(cPhi, v[cPhi] > 0.0 && v[cPhi] < 0.74, "must lie in (0, 0.74)");
    need(cG, v[cG] > 0.0 && std::isfinite(v[cG]), "must be a finite rate > 0");
    need(cE, v[cE] >= 0.0 && std::isfinite(v[cE]), "must be a finite viscosity >= 0");
    need(cS, std::isfinite(v[cS]), "must be a finite stress");
    need(cP, std::isfinite(v[cP]), "must be a finite pressure");
    // one row per state point (the mean over its seeds): a repeated row
    // would count as new data and shrink the fit's errors
    const auto [it, fresh] = rowOf.insert({{v[cPhi], v[cG], v[cE]}, lineNo});
    if (!fresh && onePerPoint)
      throw std::runtime_error(path + ":" + std::to_string(lineNo) + ": the state point " + head[cPhi] + "=" +
                               std::to_string(v[cPhi]) + ", " + head[cG] + "=" + std::to_string(v[cG]) + ", " +
                               head[cE] + "=" + std::to_string(v[cE]) + " is already on line " +
                               std::to_string(it->second) +
                               " (one row per state point: runs of several seeds are averaged into one row, "
                               "as demShear sweep writes it)");
    out.push_back({v[cPhi], v[cG], v[cE], v[cS], v[cSe], v[cP], v[cPe], v[cF] / v[cS], v[cC], v[cF]});
    if (hasRatios) {
      FlowPoint& p = out.back();
      p.lambda2 = v[cL2], p.lambda2Err = v[cL2e], p.lambda3 = v[cL3], p.lambda3Err = v[cL3e];
    }
  }
  if (out.empty()) throw std::runtime_error(path + ": no data rows (a header only): the table is empty");
  return out;
}

const std::vector<std::string>& fittableCoefficients() {
  // every scalar coefficient of the law and of mu(K), in the schema's order
  static const std::vector<std::string> n = [] {
    std::vector<std::string> v;
    for (const suspension::CoefficientSpec& k : suspension::nessSunSchema())
      if (k.part == suspension::CoefficientPart::Law) v.push_back(k.key);
    return v;
  }();
  return n;
}

double& coefficientRef(NessSunCoefficients& c, const std::string& n) {
  const suspension::CoefficientSpec* spec = suspension::coefficientSpec(n);
  if (!spec) throw std::runtime_error("unknown coefficient " + n + " (allowed: " + suspension::coefficientKeys() + ")");
  return spec->ref(c);
}

namespace {

// residual vector: ln sigma (or its contact and fluid parts) and ln P of the
// model minus the DEM's
Eigen::VectorXd residuals(const std::vector<FlowPoint>& d, const NessSunCoefficients& c, Residuals kind) {
  const int per = kind == Residuals::Split ? 3 : 2;
  Eigen::VectorXd r(per * d.size());
  auto logRatio = [](double model, double dem) {
    const double v = std::log(model) - std::log(dem);
    return std::isfinite(v) ? v : 50.0;  // a parameter set the law rejects
  };
  for (std::size_t k = 0; k < d.size(); ++k) {
    const auto s = suspension::evaluateNessSun(c, d[k].phi, d[k].gammaDotHat, d[k].etaHat);
    if (kind == Residuals::Split) {
      r[per * k] = logRatio(s.mu * s.contributions.contact(), d[k].sigmaContact);
      r[per * k + 1] = logRatio(s.mu * s.contributions.fluid(), d[k].sigmaFluid);
    } else {
      r[per * k] = logRatio(s.sigmaHat, d[k].sigma);
    }
    // no P measured (rheometer data): no residual
    r[per * k + per - 1] = std::isnan(d[k].P) ? 0.0 : logRatio(s.PHat, d[k].P);
  }
  return r;
}

// what data would constrain a coefficient the data do not
std::string constrainedBy(const std::string& key) {
  if (key.rfind("alphaHard", 0) == 0 || key.rfind("betaHard", 0) == 0)
    return "flow below phiC (the hard branch), at two or more phi for an exponent";
  if (key == "alphaQS" || key == "betaQS") return "states above phiC at low rates (the quasistatic branch)";
  if (key.rfind("alphaSoft", 0) == 0 || key.rfind("betaSoft", 0) == 0)
    return "rates where the particles' softness shows (gammaDotHat above about 1e-2)";
  if (key == "phiC") return "phi on both sides of phiC, or the divergence below it at several phi";
  return "the particle pressure P (or a normal stress) beside sigma, over a range of K = I_V + alphaK I_I^2";
}

}  // namespace

void refuseDegenerate(const Eigen::MatrixXd& J, const std::vector<std::string>& names) {
  // J^T J scaled to unit diagonal: a zero column, or a pair whose
  // correlation is within 1e-4 of 1, cannot be fitted from these data
  const Eigen::MatrixXd N = J.transpose() * J;
  const std::size_t np = names.size();
  std::string why;
  std::vector<double> norm(np);
  for (std::size_t k = 0; k < np; ++k) {
    norm[k] = std::sqrt(N(k, k));
    if (!(norm[k] > 1e-12 * std::sqrt(double(J.rows()))))
      why += "\n  " + names[k] + ": sigma and P at these state points do not depend on it; data that would: " +
             constrainedBy(names[k]);
  }
  if (why.empty() && np > 1) {
    Eigen::MatrixXd C(np, np);
    for (std::size_t a = 0; a < np; ++a)
      for (std::size_t b = 0; b < np; ++b) C(a, b) = N(a, b) / (norm[a] * norm[b]);
    const Eigen::MatrixXd inv = C.ldlt().solve(Eigen::MatrixXd::Identity(np, np));
    for (std::size_t a = 0; a < np; ++a)
      for (std::size_t b = a + 1; b < np; ++b) {
        const double corr = -inv(a, b) / std::sqrt(inv(a, a) * inv(b, b));
        if (!std::isfinite(corr) || std::fabs(corr) > 1.0 - 1e-4) {
          std::ostringstream s;
          s << "\n  " << names[a] << " and " << names[b] << ": correlation " << corr
            << " (the data move them together); hold one, or add data that separate them: " << constrainedBy(names[a])
            << "; " << constrainedBy(names[b]);
          why += s.str();
        }
      }
  }
  if (!why.empty()) throw std::runtime_error("the data cannot constrain what --fit asks for:" + why);
}

FitResult fitLaw(const std::vector<FlowPoint>& data, const NessSunCoefficients& start,
                 const std::vector<std::string>& names, int maxIterations, Residuals kind) {
  if (names.empty()) throw std::runtime_error("nothing to fit: give --fit with at least one coefficient");
  for (const FlowPoint& p : data)
    if (!(p.sigma > 0 && (std::isnan(p.P) || p.P > 0)) ||
        (kind == Residuals::Split && !(p.sigmaContact > 0 && p.sigmaFluid > 0)))
      throw std::runtime_error("flow curve has a stress or pressure that is not > 0 (NaN or non-positive) at phi " +
                               std::to_string(p.phi) + ", gammaDotHat " + std::to_string(p.gammaDotHat) +
                               ": a log residual needs positive values");
  const int per = kind == Residuals::Split ? 3 : 2;
  std::size_t m = std::size_t(per) * data.size();
  for (const FlowPoint& p : data) m -= std::isnan(p.P) ? 1 : 0;  // the residuals that exist
  const std::size_t np = names.size();
  if (m <= np) throw std::runtime_error("fewer data than coefficients to fit");

  for (std::size_t a = 0; a < np; ++a)
    for (std::size_t b = a + 1; b < np; ++b)
      if (names[a] == names[b]) throw std::runtime_error("--fit names " + names[a] + " twice");

  // Every fitted value stays in its range (NessSunSchema.hpp): prefactors
  // (logScale) are fitted as their logarithms, a coefficient bounded on both
  // sides (phiC in (0, 1)) as the logit ln((v - lo)/(hi - v)), the rest
  // (the exponents) as they are.
  std::vector<const suspension::CoefficientSpec*> spec(np);
  for (std::size_t k = 0; k < np; ++k) {
    spec[k] = suspension::coefficientSpec(names[k]);
    if (!spec[k])
      throw std::runtime_error("unknown coefficient " + names[k] + " (allowed: " + suspension::coefficientKeys() + ")");
    if (spec[k]->part != suspension::CoefficientPart::Law)
      throw std::runtime_error(names[k] + " is a normal stress ratio coefficient: sigma and P do not depend on it, so "
                               "--fit cannot vary it; demShear fit fits the ratios to the table's lambda2, lambda3 "
                               "columns (--ratios)");
  }
  auto toFit = [&](std::size_t k, double v) {
    const suspension::CoefficientSpec& q = *spec[k];
    if (q.logScale) return std::log(v);
    if (q.bounded()) return std::log((v - q.lo) / (q.hi - v));
    return v;
  };
  auto fromFit = [&](std::size_t k, double x) {
    const suspension::CoefficientSpec& q = *spec[k];
    if (q.logScale) return std::exp(x);
    if (q.bounded()) return q.lo + (q.hi - q.lo) / (1.0 + std::exp(-x));
    return x;
  };
  // d value / d fitted variable, for the errors
  auto slope = [&](std::size_t k, double v) {
    const suspension::CoefficientSpec& q = *spec[k];
    if (q.logScale) return v;
    if (q.bounded()) return (v - q.lo) * (q.hi - v) / (q.hi - q.lo);
    return 1.0;
  };
  NessSunCoefficients c = start;
  Eigen::VectorXd x(np);
  for (std::size_t k = 0; k < np; ++k) {
    const double v = spec[k]->get(c);
    const bool inside = spec[k]->logScale ? v > 0.0 : (!spec[k]->bounded() || (v > spec[k]->lo && v < spec[k]->hi));
    if (!inside || !spec[k]->allows(v))
      throw std::runtime_error("the starting value " + std::to_string(v) + " of " + names[k] + " must lie inside " +
                               (spec[k]->logScale ? std::string("(0, inf)") : spec[k]->range()) + " to fit it");
    x[k] = toFit(k, v);
  }
  auto apply = [&](const Eigen::VectorXd& v) {
    NessSunCoefficients t = start;
    for (std::size_t k = 0; k < np; ++k) spec[k]->ref(t) = fromFit(k, v[k]);
    return t;
  };
  auto jacobian = [&](const Eigen::VectorXd& v, const Eigen::VectorXd& r0) {
    Eigen::MatrixXd J(m, np);
    for (std::size_t k = 0; k < np; ++k) {
      Eigen::VectorXd w = v;
      const double h = 1e-6 * std::max(1e-3, std::fabs(v[k]));
      w[k] += h;
      J.col(k) = (residuals(data, apply(w), kind) - r0) / h;
    }
    return J;
  };

  FitResult res;
  Eigen::VectorXd r = residuals(data, apply(x), kind);
  double cost = r.squaredNorm(), lambda = 1e-3;
  int it = 0;
  for (; it < maxIterations; ++it) {
    const Eigen::MatrixXd J = jacobian(x, r);
    const Eigen::MatrixXd A = J.transpose() * J;
    const Eigen::VectorXd g = J.transpose() * r;
    bool improved = false;
    for (int tries = 0; tries < 20; ++tries) {
      Eigen::MatrixXd Ad = A;
      Ad.diagonal() += lambda * A.diagonal().cwiseMax(1e-12);
      const Eigen::VectorXd step = Ad.ldlt().solve(-g);
      const Eigen::VectorXd xn = x + step;
      const Eigen::VectorXd rn = residuals(data, apply(xn), kind);
      const double cn = rn.squaredNorm();
      if (cn < cost) {
        const double rel = (cost - cn) / std::max(cost, 1e-300);
        x = xn;
        r = rn;
        cost = cn;
        lambda = std::max(lambda / 3.0, 1e-12);
        improved = true;
        if (rel < 1e-12 || step.norm() < 1e-12 * (1.0 + x.norm())) res.converged = true;
        break;
      }
      lambda *= 4.0;
    }
    if (!improved) {
      res.converged = true;  // no descent direction left: at a minimum
      break;
    }
    if (res.converged) break;
  }
  res.iterations = it + 1;
  res.coeffs = apply(x);
  res.names = names;
  const Eigen::MatrixXd J = jacobian(x, r);
  refuseDegenerate(J, names);
  const double s2 = cost / double(m - np);
  const Eigen::MatrixXd cov = (J.transpose() * J).ldlt().solve(Eigen::MatrixXd::Identity(np, np)) * s2;
  for (std::size_t k = 0; k < np; ++k) {
    const double e = std::sqrt(std::max(0.0, cov(k, k)));
    const double v = fromFit(k, x[k]);
    res.values.push_back(v);
    res.errors.push_back(slope(k, v) * e);  // e.g. d alpha = alpha d ln(alpha)
  }
  for (std::size_t k = 0; k < data.size(); ++k) {
    res.residualSigma.push_back(r[per * k]);  // (Split: the contact part)
    res.residualP.push_back(std::isnan(data[k].P) ? NAN : r[per * k + per - 1]);
  }
  res.rms = std::sqrt(cost / double(m));
  return res;
}

}  // namespace demShear
