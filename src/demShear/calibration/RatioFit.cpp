#include "RatioFit.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>
#include <stdexcept>

namespace demShear {

bool parseRatioForm(const std::string& text, RatioForm& form) {
  for (RatioForm f : {RatioForm::Linear, RatioForm::Constant, RatioForm::Held})
    if (text == name(f)) {
      form = f;
      return true;
    }
  return false;
}

const char* name(RatioForm f) {
  switch (f) {
    case RatioForm::Linear: return "linear";
    case RatioForm::Constant: return "constant";
    case RatioForm::Held: return "held";
  }
  return "unknown";
}

std::vector<std::size_t> rateIndependentPoints(const std::vector<FlowPoint>& data, double stMax) {
  std::vector<std::size_t> out;
  for (std::size_t k = 0; k < data.size(); ++k)
    if (data[k].St() <= stMax && std::isfinite(data[k].lambda2) && std::isfinite(data[k].lambda3)) out.push_back(k);
  return out;
}

namespace {

struct LinearFit {
  std::vector<double> value, error;
};

// weighted least squares of y = X b
LinearFit fitLinear(const Eigen::MatrixXd& X, const std::vector<double>& y, const std::vector<double>& w) {
  const int m = int(y.size()), p = int(X.cols());
  const Eigen::VectorXd Y = Eigen::Map<const Eigen::VectorXd>(y.data(), m);
  const Eigen::VectorXd W = Eigen::Map<const Eigen::VectorXd>(w.data(), m);
  const Eigen::MatrixXd XtW = X.transpose() * W.asDiagonal();
  const Eigen::MatrixXd N = XtW * X;
  const Eigen::VectorXd b = N.ldlt().solve(XtW * Y);
  const Eigen::VectorXd r = Y - X * b;
  const double chi2 = r.dot(W.asDiagonal() * r);
  const Eigen::MatrixXd cov = N.inverse() * (chi2 / double(m - p));
  LinearFit f;
  for (int k = 0; k < p; ++k) {
    f.value.push_back(b[k]);
    f.error.push_back(std::sqrt(std::max(0.0, cov(k, k))));
  }
  return f;
}

}  // namespace

RatioFitResult fitNormalStressRatios(const std::vector<FlowPoint>& data, const suspension::NormalStressRatios& start,
                                     double phiC, RatioForm form, double stMax) {
  RatioFitResult res;
  res.ratios = start;
  res.used = rateIndependentPoints(data, stMax);
  auto refuse = [&](const std::string& why) {
    std::ostringstream s;
    s << "the normal stress ratios (--ratios " << name(form) << "): " << why;
    throw std::runtime_error(s.str());
  };
  if (form != RatioForm::Held) {
    const bool linear = form == RatioForm::Linear;
    double phiMin = 1.0, phiMax = 0.0;
    std::set<double> below, above;
    for (std::size_t k : res.used) {
      phiMin = std::min(phiMin, data[k].phi), phiMax = std::max(phiMax, data[k].phi);
      (data[k].phi < phiC ? below : above).insert(data[k].phi);
    }
    if (linear && below.size() < 2) {
      std::ostringstream s;
      s << "the slope below phiC = " << phiC << " needs points at two or more phi below it; the table has "
        << below.size() << " (--ratios constant fits one value)";
      refuse(s.str());
    }
    // the slope above phiC where the table has a phi beyond phiC
    const bool withAbove = linear && !above.empty() && phiMax > phiC;
    const std::size_t p = linear ? (withAbove ? 3 : 2) : 1;
    if (res.used.size() <= p) {
      std::ostringstream s;
      s << res.used.size() << " point(s) of the table have lambda2, lambda3 and St <= " << stMax << ", more than "
        << p << " needed (a table of demShear sweep at viscous or quasistatic state points has them; --ratios held "
           "keeps the start's)";
      refuse(s.str());
    }
    suspension::NormalStressRatios r = start;
    r.lambdaPhiMin = linear ? phiMin : 0.0;
    r.lambdaPhiMax = withAbove ? phiMax : 1.0;
    bool weighted = true;
    for (std::size_t k : res.used)
      weighted = weighted && data[k].lambda2Err > 0.0 && data[k].lambda3Err > 0.0 &&
                 std::isfinite(data[k].lambda2Err) && std::isfinite(data[k].lambda3Err);
    Eigen::MatrixXd X(res.used.size(), p);
    std::vector<double> y2, y3, w2, w3;
    for (std::size_t i = 0; i < res.used.size(); ++i) {
      const FlowPoint& q = data[res.used[i]];
      const double x = std::min(std::max(q.phi, r.lambdaPhiMin), r.lambdaPhiMax) - phiC;
      X(i, 0) = 1.0;
      if (p > 1) X(i, 1) = std::min(x, 0.0);
      if (p > 2) X(i, 2) = std::max(x, 0.0);
      y2.push_back(q.lambda2), y3.push_back(q.lambda3);
      w2.push_back(weighted ? 1.0 / (q.lambda2Err * q.lambda2Err) : 1.0);
      w3.push_back(weighted ? 1.0 / (q.lambda3Err * q.lambda3Err) : 1.0);
    }
    const LinearFit f2 = fitLinear(X, y2, w2), f3 = fitLinear(X, y3, w3);
    const char* keys2[3] = {"lambda2", "lambda2SlopeBelow", "lambda2SlopeAbove"};
    const char* keys3[3] = {"lambda3", "lambda3SlopeBelow", "lambda3SlopeAbove"};
    double* v2[3] = {&r.lambda2, &r.lambda2SlopeBelow, &r.lambda2SlopeAbove};
    double* v3[3] = {&r.lambda3, &r.lambda3SlopeBelow, &r.lambda3SlopeAbove};
    for (std::size_t k = 0; k < 3; ++k) {
      *v2[k] = k < p ? f2.value[k] : 0.0;
      *v3[k] = k < p ? f3.value[k] : 0.0;
      if (k < p) res.errors[keys2[k]] = f2.error[k], res.errors[keys3[k]] = f3.error[k];
    }
    res.ratios = r;
  }
  double s2 = 0.0, s3 = 0.0;
  for (std::size_t k : res.used) {
    const suspension::RatiosAt a = suspension::normalStressRatios(res.ratios, phiC, data[k].phi);
    res.residual2.push_back(a.lambda2 - data[k].lambda2);
    res.residual3.push_back(a.lambda3 - data[k].lambda3);
    s2 += res.residual2.back() * res.residual2.back();
    s3 += res.residual3.back() * res.residual3.back();
  }
  if (!res.used.empty()) res.rms2 = std::sqrt(s2 / res.used.size()), res.rms3 = std::sqrt(s3 / res.used.size());
  return res;
}

}  // namespace demShear
