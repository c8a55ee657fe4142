// Dimensional (rheometer) flow curves: rows made from known coefficients by
// the law, with 2% noise, are read, made dimensionless and fitted back
// within their errors from sigma alone; a coefficient the data cannot
// constrain is refused with the data that would; bad tables are refused.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <stdexcept>

#include "calibration/Fit.hpp"
#include "calibration/RheometerData.hpp"

using namespace demShear;

namespace {

const double d = 1e-4, rho = 1000, kn = 1.0, etaF = 1e-3;

std::string write(const std::string& name, const std::string& text) {
  const auto p = std::filesystem::temp_directory_path() / name;
  std::ofstream(p) << text;
  return p.string();
}

// phi 0.50-0.56 below phiC, rates 0.1-100 1/s (viscous), sigma from the law
std::string synthetic(const suspension::NessSunCoefficients& truth, double noise) {
  suspension::SuspensionMaterial m;
  m.d = d, m.rho = rho, m.kn = kn, m.etaF = etaF;
  const suspension::NessSunLaw law(truth, m);
  std::mt19937 gen(7);
  std::normal_distribution<double> n(0.0, noise);
  std::string s = "# rheometer data made from the Ness & Sun law (known coefficients)\n# d 1e-4\n# rho 1000\n"
                  "# kn 1\n# etaFluid 1e-3\nphi,gammaDot,sigma,sigma_err\n";
  for (double phi : {0.50, 0.52, 0.54, 0.56})
    for (double g : {0.1, 1.0, 10.0, 100.0}) {
      const double sigma = law.shearStress(phi, g) * std::exp(n(gen));
      char row[200];
      std::snprintf(row, sizeof row, "%.3f,%.6g,%.10g,%.6g\n", phi, g, sigma, noise * sigma);
      s += row;
    }
  return s;
}

}  // namespace

TEST(RheometerData, FitsKnownCoefficientsBackFromSigmaAlone) {
  suspension::NessSunCoefficients truth;
  truth.alphaHardF = 0.05;
  truth.phiC = 0.59;
  const std::string path = write("rheometerKnown.csv", synthetic(truth, 0.02));
  suspension::SuspensionMaterial m;
  const std::vector<FlowPoint> data = readRheometerData(path, {}, m);
  ASSERT_EQ(data.size(), 16u);
  EXPECT_EQ(m.d, d);
  EXPECT_TRUE(std::isnan(data[0].P));
  // the scalings of NessSunLaw.hpp, by hand: t0 = sqrt(rho d^3/kn) = 3.162e-5 s
  EXPECT_NEAR(data[0].gammaDotHat, 0.1 * std::sqrt(rho * d * d * d / kn), 1e-18);
  EXPECT_NEAR(data[0].etaHat, etaF / std::sqrt(kn * rho * d), 1e-15);
  const FitResult r = fitLaw(data, {}, {"alphaHardF", "phiC"});
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(r.values[0], 0.05, 3 * r.errors[0]) << "+- " << r.errors[0];
  EXPECT_NEAR(r.values[1], 0.59, 3 * r.errors[1]) << "+- " << r.errors[1];
  EXPECT_LT(r.errors[0], 0.01);
  EXPECT_NEAR(r.rms, 0.02, 0.01);  // the noise put in
}

TEST(RheometerData, RefusesWhatTheDataCannotConstrain) {
  const std::string path = write("rheometerBelowPhiC.csv", synthetic({}, 0.02));
  suspension::SuspensionMaterial m;
  const std::vector<FlowPoint> data = readRheometerData(path, {}, m);
  try {
    fitLaw(data, {}, {"alphaHardF", "alphaQS"});
    FAIL() << "alphaQS from data below phiC";
  } catch (const std::runtime_error& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("alphaQS: sigma and P at these state points do not depend on it"), std::string::npos) << w;
    EXPECT_NE(w.find("states above phiC at low rates"), std::string::npos) << w;
  }
}

TEST(RheometerData, BadTablesAreNamed) {
  suspension::SuspensionMaterial m;
  auto refused = [&](const std::string& name, const std::string& text, const DataMaterial& flags,
                     const std::string& expect) {
    try {
      readRheometerData(write(name, text), flags, m);
      ADD_FAILURE() << name << " was read";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(expect), std::string::npos) << name << ": " << e.what();
    }
  };
  const std::string mat = "# d 1e-4\n# rho 1000\n# kn 1\n# etaFluid 1e-3\n";
  refused("r1.csv", mat + "phi,gammaDot,sigma_kPa\n0.5,1,2\n", {}, ":5: unknown column 'sigma_kPa'");
  refused("r2.csv", mat + "phi,gammaDot\n0.5,1\n", {}, "no column sigma");
  refused("r3.csv", mat + "phi,gammaDot,sigma\n0.5,1,nan\n", {}, ":6: sigma is not a finite number");
  refused("r4.csv", mat + "phi,gammaDot,sigma\n0.5,1,2\n0.5,1,3\n", {}, ":7: the state point phi 0.5, gammaDot 1 is already on line 6");
  refused("r5.csv", "# d 1e-4\n# rho 1000\n# kn 1\nphi,gammaDot,sigma\n0.5,1,2\n", {}, "etaFluid (fluid viscosity [Pa s]) is missing");
  DataMaterial other;
  other.d = 2e-4;
  refused("r6.csv", mat + "phi,gammaDot,sigma\n0.5,1,2\n", other, "d 0.000100 in the file differs from --d 0.000200");
  refused("r7.csv", mat + "phi,gammaDot,sigma\n", {}, "the table is empty");
  refused("r8.csv", mat + "phi,gammaDot,sigma\n0.8,1,2\n", {}, "phi must lie in (0, 0.74)");
  // the material from flags alone, P optional per row
  DataMaterial all;
  all.d = 1e-4, all.rho = 1000, all.kn = 1, all.etaF = 1e-3;
  const auto rows = readRheometerData(write("r9.csv", "phi,gammaDot,sigma,P\n0.5,1,2,\n0.52,1,3,4\n"), all, m);
  EXPECT_TRUE(std::isnan(rows[0].P));
  EXPECT_NEAR(rows[1].P, 4 * d / kn, 1e-18);
}

// P, N1, N2 give the normal stress ratios: Morris & Boulay's lambda2 0.8,
// lambda3 0.5 by hand: Sigma = -(3P/2.3) diag(1, 0.8, 0.5) for P = 2.3 is
// diag(-3, -2.4, -1.5), so N1 = -0.6, N2 = -0.9
TEST(RheometerData, NormalStressDifferencesGiveTheRatios) {
  DataMaterial all;
  all.d = 1e-4, all.rho = 1000, all.kn = 1, all.etaF = 1e-3;
  suspension::SuspensionMaterial m;
  const auto rows =
      readRheometerData(write("rN.csv", "phi,gammaDot,sigma,P,N1,N2\n0.5,1,2,2.3,-0.6,-0.9\n0.52,1,3,4,,\n"), all, m);
  EXPECT_NEAR(rows[0].lambda2, 0.8, 1e-14);
  EXPECT_NEAR(rows[0].lambda3, 0.5, 1e-14);
  EXPECT_TRUE(std::isnan(rows[1].lambda2));
  EXPECT_THROW(readRheometerData(write("rN2.csv", "phi,gammaDot,sigma,N1,N2\n0.5,1,2,-0.6,-0.9\n"), all, m),
               std::runtime_error);
}
