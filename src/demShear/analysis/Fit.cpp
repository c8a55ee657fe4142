#include "Fit.hpp"

#include "NessSunCoefficientsIO.hpp"

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace demShear {

using suspension::NessSunCoefficients;

std::vector<FlowPoint> readFlowCurve(const std::string& path) {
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
  const std::size_t cPhi = col("phi"), cG = col("gammaDotHat"), cE = col("etaHat"),
                    cS = col("sigmaXY"), cSe = col("sigmaXY_err"), cP = col("P"), cPe = col("P_err"),
                    cF = col("sigmaXY_fluid");
  std::vector<FlowPoint> out;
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
    const std::size_t cC = col("sigmaXY_contact");
    out.push_back({v[cPhi], v[cG], v[cE], v[cS], v[cSe], v[cP], v[cPe], v[cF] / v[cS], v[cC], v[cF]});
  }
  return out;
}

const std::vector<std::string>& fittableCoefficients() {
  // every scalar coefficient of the law and of eq. 9 (the key names of
  // NessSunCoefficientsIO.hpp, the same as the OpenFOAM keywords)
  static const std::vector<std::string> n = [] {
    std::vector<std::string> v;
    for (const auto& k : suspension::nessSunScalarKeys()) v.push_back(k.first);
    for (const char* k : {"alphaK", "mu0", "mu1", "mu2"}) v.push_back(k);
    return v;
  }();
  return n;
}

double& coefficientRef(NessSunCoefficients& c, const std::string& n) {
  for (const auto& k : suspension::nessSunScalarKeys())
    if (n == k.first) return c.*(k.second);
  for (const auto& k : suspension::stressRatioKeys())
    if (n == k.first) return c.stressRatio.*(k.second);
  std::string all;
  for (const auto& k : fittableCoefficients()) all += (all.empty() ? "" : ", ") + k;
  throw std::runtime_error("unknown coefficient " + n + " (allowed: " + all + ")");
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
    r[per * k + per - 1] = logRatio(s.PHat, d[k].P);
  }
  return r;
}

}  // namespace

FitResult fitLaw(const std::vector<FlowPoint>& data, const NessSunCoefficients& start,
                 const std::vector<std::string>& names, int maxIterations, Residuals kind) {
  if (names.empty()) throw std::runtime_error("nothing to fit: give --fit with at least one coefficient");
  for (const FlowPoint& p : data)
    if (!(p.sigma > 0 && p.P > 0) || (kind == Residuals::Split && !(p.sigmaContact > 0 && p.sigmaFluid > 0)))
      throw std::runtime_error("flow curve has a non-positive stress or pressure (phi " +
                               std::to_string(p.phi) + ", gammaDotHat " + std::to_string(p.gammaDotHat) + ")");
  const int per = kind == Residuals::Split ? 3 : 2;
  const std::size_t m = std::size_t(per) * data.size(), np = names.size();
  if (m <= np) throw std::runtime_error("fewer data than coefficients to fit");

  // Prefactors (alpha*, mu*) must stay positive: they are fitted as their
  // logarithms. Exponents and phiC are fitted as they are.
  std::vector<bool> logScale(np);
  for (std::size_t k = 0; k < np; ++k)
    logScale[k] = names[k].rfind("alpha", 0) == 0 || names[k].rfind("mu", 0) == 0;
  NessSunCoefficients c = start;
  Eigen::VectorXd x(np);
  for (std::size_t k = 0; k < np; ++k) {
    const double v = coefficientRef(c, names[k]);
    if (logScale[k] && !(v > 0.0))
      throw std::runtime_error("the starting value of " + names[k] + " must be > 0 to fit it");
    x[k] = logScale[k] ? std::log(v) : v;
  }
  auto apply = [&](const Eigen::VectorXd& v) {
    NessSunCoefficients t = start;
    for (std::size_t k = 0; k < np; ++k) coefficientRef(t, names[k]) = logScale[k] ? std::exp(v[k]) : v[k];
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
  const double s2 = cost / double(m - np);
  const Eigen::MatrixXd cov = (J.transpose() * J).ldlt().solve(Eigen::MatrixXd::Identity(np, np)) * s2;
  for (std::size_t k = 0; k < np; ++k) {
    const double e = std::sqrt(std::max(0.0, cov(k, k)));
    const double v = logScale[k] ? std::exp(x[k]) : x[k];
    res.values.push_back(v);
    res.errors.push_back(logScale[k] ? v * e : e);  // d alpha = alpha d ln(alpha)
  }
  for (std::size_t k = 0; k < data.size(); ++k) {
    res.residualSigma.push_back(r[per * k]);  // (Split: the contact part)
    res.residualP.push_back(r[per * k + per - 1]);
  }
  res.rms = std::sqrt(cost / double(m));
  return res;
}

}  // namespace demShear
