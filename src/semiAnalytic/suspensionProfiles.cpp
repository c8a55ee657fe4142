// suspensionProfiles: semi-analytic solutions of the tutorials' flows for a
// uniform-phi Ness-Sun suspension, and their comparison with OpenFOAM.
//
//   suspensionProfiles channel --coeffs C --phi 0.6 --G 2.3 --h 5e-3
//       [--foam-y Y --foam-u U --foam-tau TAU --csv out.csv --tol-u 0.01 --tol-tau 0.01]
//   suspensionProfiles couette --coeffs C --phi 0.6 --U 0.1 --H 5e-3 [...]
//   suspensionProfiles taylorCouette --coeffs C --phi 0.6 --Ri 0.01 --Ro 0.03 --omega 10 [...]
//   suspensionProfiles channelMigration --coeffs C --phi 0.55 --G 2.3 --h 5e-3
//       [--foam-y Y --foam-u U --foam-phi PHI --csv out.csv --tol-u 0.01 --tol-phi 0.01]
//       (the steady state of shear-induced migration, --phi the mean)
//   suspensionProfiles taylorCouetteMigration --coeffs C --phi 0.55 --Ri 0.01 --Ro 0.03 --omega 1
//       [--lambda2 0.8 --foam-y C --foam-u U --foam-phi PHI --csv out.csv --tol-u 0.01 --tol-phi 0.01]
//   suspensionProfiles pipe --coeffs C --phi 0.6 --G 46 --R 5e-3
//       [--foam-y C --foam-u U --foam-v V --csv out.csv --tol-u 0.01 --tol-q 0.01]
//       (axisymmetric pipe along x: the profile and the flow rate)
//   suspensionProfiles pipeCurve --coeffs C --phi 0.6 --R 5e-3 --G 30 46 80 [--csv out.csv]
//       (the pump curve: dp/dx = rho G against Q)
//   suspensionProfiles pipeMigration --coeffs C --phi 0.5 --G 1 --R 5e-3 [--delivered]
//       [--foam-y C --foam-u U --foam-phi PHI --foam-v V --csv out.csv --tol-u 0.01 --tol-phi 0.01
//        --tol-q 0.01 --tol-delivered 1e-3]
//       (the steady migration state of the pipe; --phi the area mean, or the
//       delivered, flow-weighted one)
//   suspensionProfiles pipeMigrationCurve --coeffs C --phi 0.5 --R 5e-3 --G 0.1 1 10 [--csv out.csv]
//       (the pump curve with the developed wall layer at the delivered phi,
//       beside the uniform-phi curve)
//   suspensionProfiles slump --coeffs C --phi 0.6 --R0 0.025 --H0 0.05
//       [--foam-c C --foam-alpha A --csv shape.csv --regime spread --tol 0.05]
//       (a cylinder released on a plate, axis along y: the shapes at rest of
//       the spread and slump regimes, and OpenFOAM's front radius and height)
//
// C is constant/transportProperties as `foamDictionary -expand` prints it
// (so #include'd coefficient files count); its NessSunCoeffs are used, with
// rho from there or, as the model takes it, from the enclosing dictionary
// (--phase NAME for a VOF phase; else the file's top level).
// The OpenFOAM inputs are the values foamDictionary prints for the cell
// centres (C), U, and the wall shear stress (kinematic, from the
// wallShearStress function object). Prints the relative L2 error of the
// velocity and the wall shear stress error; exits 1 when above tolerance.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <initializer_list>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "coefficientFiles/FoamText.hpp"
#include "coefficientFiles/NessSunCoefficientsIO.hpp"
#include "Profiles.hpp"

using namespace suspension;

namespace {

struct Comparison {
  std::string foamY, foamU, foamTau, foamNu, csv;
  double tolU = -1.0, tolTau = -1.0;
  int radialComponent = -1;  // for Taylor-Couette: positions are (x, y)
  bool axial = false;        // for the pipe: r = hypot(y, z), velocity ux
};

// A file's text, read once however many comparisons use it (the pipe's U
// serves the profile and the flow rate)
const std::string& fileText(const std::string& path) {
  static std::map<std::string, std::string> cache;
  auto it = cache.find(path);
  if (it == cache.end()) it = cache.emplace(path, readText(path)).first;
  return it->second;
}

// The indices of pos in increasing order (OpenFOAM's cells need not be)
std::vector<size_t> increasingOrder(const std::vector<double>& pos) {
  std::vector<size_t> order(pos.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return pos[a] < pos[b]; });
  return order;
}

// Relative L2 error of OpenFOAM's values against the exact ones
struct RelativeL2 {
  double num = 0.0, den = 0.0;
  void add(double foam, double exact) {
    num += (foam - exact) * (foam - exact);
    den += exact * exact;
  }
  double error() const { return std::sqrt(num / den); }
};

// CSV text: a header, then rows of %.10g values
struct Csv {
  std::string text;
  explicit Csv(const std::string& header) : text(header + "\n") {}
  void row(std::initializer_list<double> values) {
    char b[32];
    bool first = true;
    for (double v : values) {
      std::snprintf(b, sizeof b, "%s%.10g", first ? "" : ",", v);
      text += b;
      first = false;
    }
    text += "\n";
  }
  // through a temporary file: never a half-written file
  void write(const std::string& path) const {
    if (path.empty()) return;
    std::FILE* out = std::fopen((path + ".tmp").c_str(), "w");
    if (!out) return;
    std::fputs(text.c_str(), out);
    std::fclose(out);
    std::rename((path + ".tmp").c_str(), path.c_str());
  }
};

// false, with a FAIL line, where a tolerance is given and the error is above it
bool withinTolerance(const char* what, double error, double tol) {
  if (tol >= 0 && !(error <= tol)) {
    std::printf("FAIL: %s error %.3e above tolerance %.3e\n", what, error, tol);
    return false;
  }
  return true;
}

// OpenFOAM's cell positions and velocities as the profile sees them:
// cylindrical (Taylor-Couette) r = hypot(x, y) with the azimuthal velocity
// (-y ux + x uy)/r; axial (the pipe along x) r = hypot(y, z) with ux; else
// y with the velComponent-th component
void positionsAndVelocities(const Comparison& c, int velComponent, std::vector<double>& pos,
                            std::vector<double>& u) {
  const std::string &cText = fileText(c.foamY), &uText = fileText(c.foamU);
  pos.clear(), u.clear();
  if (c.radialComponent >= 0) {
    const auto c3 = foamComponents(cText), u3 = foamComponents(uText);
    const auto &x = c3[0], &y = c3[1], &ux = u3[0], &uy = u3[1];
    for (size_t i = 0; i < x.size(); ++i) pos.push_back(std::hypot(x[i], y[i]));
    if (ux.size() != x.size()) u.assign(ux.size(), 0.0);  // the caller reports the mismatch
    else
      for (size_t i = 0; i < x.size(); ++i) u.push_back((-y[i] * ux[i] + x[i] * uy[i]) / pos[i]);
  } else if (c.axial) {
    const auto c3 = foamComponents(cText);
    const auto &y = c3[1], &z = c3[2];
    for (size_t i = 0; i < y.size(); ++i) pos.push_back(std::hypot(y[i], z[i]));
    u = foamComponent(uText, 0);
  } else {
    pos = foamComponent(cText, 1);
    u = foamComponent(uText, velComponent);
  }
}

// Compare OpenFOAM's profile with the semi-analytic one at its positions.
int compare(const Comparison& c, const std::function<double(double)>& exact, double tauExact,
            double rho, const char* posName, int velComponent) {
  if (c.foamY.empty() || c.foamU.empty()) return 0;
  std::vector<double> pos, u;
  positionsAndVelocities(c, velComponent, pos, u);
  if (pos.size() != u.size()) {
    std::cerr << "suspensionProfiles: " << pos.size() << " positions but " << u.size()
              << " velocities\n";
    return 2;
  }
  RelativeL2 l2;
  Csv csv(std::string(posName) + ",U_openfoam,U_semianalytic");
  for (size_t k : increasingOrder(pos)) {
    const double ue = exact(pos[k]);
    l2.add(u[k], ue);
    csv.row({pos[k], u[k], ue});
  }
  csv.write(c.csv);
  const double errU = l2.error();
  std::printf("velocity profile: relative L2 error %.3e over %zu cells\n", errU, pos.size());

  double errTau = 0.0;
  if (!c.foamTau.empty()) {
    const std::vector<double> t = foamNumbers(fileText(c.foamTau));
    // mean magnitude over the wall faces (kinematic, times rho)
    double sum = 0.0;
    size_t n = 0;
    for (size_t i = 0; i + 2 < t.size(); i += 3, ++n)
      sum += std::sqrt(t[i] * t[i] + t[i + 1] * t[i + 1] + t[i + 2] * t[i + 2]);
    const double tauFoam = rho * sum / std::max<size_t>(n, 1);
    errTau = std::fabs(tauFoam - tauExact) / tauExact;
    std::printf("wall shear stress: OpenFOAM %.6g Pa, semi-analytic %.6g Pa, relative error %.3e\n",
                tauFoam, tauExact, errTau);
  }
  bool ok = withinTolerance("velocity", errU, c.tolU);
  if (!c.foamTau.empty()) ok = withinTolerance("wall shear stress", errTau, c.tolTau) && ok;
  return ok ? 0 : 1;
}

// The steady migration states: the relative L2 errors of OpenFOAM's phi and
// U (cell values at the cell centres' positions, as positionsAndVelocities
// takes them) against the semi-analytic profiles phiExact and uExact
int compareMigration(const Comparison& c, const std::string& foamPhi, double tolPhi, const char* posName,
                     const std::function<double(double)>& phiExact,
                     const std::function<double(double)>& uExact) {
  if (c.foamY.empty() || c.foamU.empty() || foamPhi.empty()) return 0;
  std::vector<double> pos, u;
  positionsAndVelocities(c, 0, pos, u);
  const auto phi = foamNumbers(fileText(foamPhi));
  if (pos.size() != u.size() || pos.size() != phi.size()) {
    std::cerr << "suspensionProfiles: " << pos.size() << " positions, " << u.size() << " velocities and "
              << phi.size() << " solid fractions\n";
    return 2;
  }
  RelativeL2 l2u, l2phi;
  Csv csv(std::string(posName) + ",phi_openfoam,phi_semianalytic,U_openfoam,U_semianalytic");
  for (size_t k : increasingOrder(pos)) {
    const double ue = uExact(pos[k]), pe = phiExact(pos[k]);
    l2u.add(u[k], ue);
    l2phi.add(phi[k], pe);
    csv.row({pos[k], phi[k], pe, u[k], ue});
  }
  csv.write(c.csv);
  const double errU = l2u.error(), errPhi = l2phi.error();
  std::printf("solid fraction profile: relative L2 error %.3e over %zu cells\n", errPhi, pos.size());
  std::printf("velocity profile: relative L2 error %.3e over %zu cells\n", errU, pos.size());
  const bool okPhi = withinTolerance("solid fraction", errPhi, tolPhi);
  const bool okU = withinTolerance("velocity", errU, c.tolU);
  return okPhi && okU ? 0 : 1;
}

// The shape of a VOF phase on an axisymmetric mesh about the y axis with the
// plate at y = 0: the mesh's columns of cells (cells of one radius, r =
// hypot(x, z)), each column's height h = sum alpha dy (the cells' faces
// midway between centres, the first at y = 0), the front radius where the
// bottom cells' alpha falls through 1/2 (the outermost crossing, linear
// between centres), the height at the axis (the innermost column) and the
// volume 2 pi sum r h dr of the whole cylinder (the columns bounded so
// that each cell centre is the centroid of its wedge ring).
struct Shape {
  std::vector<double> r, h;
  double frontRadius = 0.0, axisHeight = 0.0, volume = 0.0;
};

Shape measureShape(const std::string& cText, const std::string& alphaText) {
  const auto c3 = foamComponents(cText);
  const auto &x = c3[0], &y = c3[1], &z = c3[2];
  const auto alpha = foamNumbers(alphaText);
  if (x.size() != alpha.size())
    throw std::runtime_error(std::to_string(x.size()) + " cell centres but " +
                             std::to_string(alpha.size()) + " alpha values");
  std::vector<double> rad(x.size());
  for (size_t i = 0; i < x.size(); ++i) rad[i] = std::hypot(x[i], z[i]);
  std::vector<size_t> order(x.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  const double tol = 1e-9 * (1.0 + *std::max_element(rad.begin(), rad.end()));
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return std::fabs(rad[a] - rad[b]) > tol ? rad[a] < rad[b] : y[a] < y[b];
  });
  Shape s;
  std::vector<double> bottom;  // alpha of each column's lowest cell
  for (size_t k = 0; k < order.size();) {
    size_t end = k;
    while (end < order.size() && std::fabs(rad[order[end]] - rad[order[k]]) <= tol) ++end;
    double face = 0.0, h = 0.0;
    for (size_t j = k; j < end; ++j) {
      const double top = 2.0 * y[order[j]] - face;
      h += alpha[order[j]] * (top - face);
      face = top;
    }
    s.r.push_back(rad[order[k]]);
    s.h.push_back(h);
    bottom.push_back(alpha[order[k]]);
    k = end;
  }
  if (s.r.empty()) throw std::runtime_error("no cells");
  s.axisHeight = s.h.front();
  for (size_t i = 0; i + 1 < s.r.size(); ++i)
    if (bottom[i] >= 0.5 && bottom[i + 1] < 0.5)
      s.frontRadius = s.r[i] + (bottom[i] - 0.5) / (bottom[i] - bottom[i + 1]) * (s.r[i + 1] - s.r[i]);
  // columns' outer faces from their centroids, the first from the axis: a
  // wedge ring from a to b has its centroid at c = (2/3)(b^3 - a^3)/(b^2 - a^2),
  // so b solves (2/3) b^2 + ((2/3) a - c) b + (2/3) a^2 - c a = 0
  double face = 0.0;
  for (size_t i = 0; i < s.r.size(); ++i) {
    const double a = face, c = s.r[i], q = 2.0 / 3.0, bq = q * a - c, cq = q * a * a - c * a;
    const double outer = (-bq + std::sqrt(bq * bq - 4.0 * q * cq)) / (2.0 * q);
    s.volume += M_PI * (outer * outer - face * face) * s.h[i];
    face = outer;
  }
  return s;
}

void describe(const NessSunLaw& law, double phi, double gammaDot, const char* where) {
  const NessSunState s = law.state(phi, gammaDot);
  std::printf("%s: gammaDot %.4g 1/s, gammaDotHat %.3g, St %.3g, regime %s, fluid share %.2f\n",
              where, gammaDot, s.gammaDotHat, s.St, name(s.regime), s.fluidFraction());
}

/// The wall layer's thickness R - r*, phi(r*) = phi: where the material is
/// leaner than what the pipe delivers (phi falls outwards in the sheared zone)
double wallLayer(const suspension::PipeMigrationProfile& p, double phi, double R) {
  if (!(p.solidFraction(R) < phi)) return 0.0;
  double lo = p.plugRadius(), hi = R;
  for (int it = 0; it < 100 && hi - lo > 1e-12 * R; ++it) {
    const double m = 0.5 * (lo + hi);
    (p.solidFraction(m) < phi ? hi : lo) = m;
  }
  return R - 0.5 * (lo + hi);
}

/// Every option of every subcommand: CLI11 binds them here, the run
/// functions read them
struct Options {
  std::string coeffsFile, phase;
  double phi = 0.0;
  Comparison cmp;
  double G = 0.0, h = 0.0, Uw = 0.0, H = 0.0, Ri = 0.0, Ro = 0.0, omega = 0.0, R = 0.0;
  double tolQ = -1.0, tolPhi = -1.0, tolDelivered = -1.0, flowRate = 0.0, lambda2 = 0.8;
  double phiDilute = suspension::kDefaultPhiDilute;
  bool channelDelivered = false, delivered = false;
  std::string foamV, foamPhi, curveCsv;
  std::vector<double> Gs;
  CLI::Option* flowRateOption = nullptr;  // channelMigration --flow-rate
  CLI::Option* lambda2Option = nullptr;   // taylorCouetteMigration --lambda2
  double R0 = 0.0, H0 = 0.0, gravity = 9.81, tolShape = -1.0, tolVolume = -1.0;
  std::string foamC, foamAlpha, shapeCsv, regime = "spread";
};

using Run = int (*)(const NessSunLaw&, Options&);

// the options more than one subcommand takes, each declared once
void addPhiDilute(CLI::App* s, Options& o) {
  s->add_option("--phi-dilute", o.phiDilute, "the migration's phiDilute: below it its P goes to zero with phi, [0, phiC)")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
}
CLI::Option* addPressureGradient(CLI::App* s, Options& o) {
  return s->add_option("--G", o.G, "kinematic pressure gradient [m/s^2]")->check(CLI::PositiveNumber);
}
void addPressureGradients(CLI::App* s, Options& o) {
  s->add_option("--G", o.Gs, "kinematic pressure gradients [m/s^2]")->required()->check(CLI::PositiveNumber);
}
void addHalfWidth(CLI::App* s, Options& o) {
  s->add_option("--h", o.h, "channel half-width [m]")->required()->check(CLI::PositiveNumber);
}
void addPipeRadius(CLI::App* s, Options& o) {
  s->add_option("--R", o.R, "pipe radius [m]")->required()->check(CLI::PositiveNumber);
}

// the material and its solid fraction, which every subcommand needs
void addMaterial(CLI::App* s, Options& o) {
  s->add_option("--coeffs", o.coeffsFile, "transportProperties as printed by foamDictionary -expand (its NessSunCoeffs are used)")
      ->required()
      ->check(CLI::ExistingFile);
  s->add_option("--phi", o.phi, "uniform solid fraction [-]")->required()->check(CLI::Range(0.0, 1.0));
  s->add_option("--phase", o.phase, "the VOF phase whose NessSunCoeffs these are: its rho is the law's where NessSunCoeffs has none");
}

// and OpenFOAM's fields to compare with, for the profile subcommands
void addComparison(CLI::App* s, Options& o) {
  addMaterial(s, o);
  Comparison& cmp = o.cmp;
  s->add_option("--foam-y", cmp.foamY, "OpenFOAM cell centres (foamDictionary -value of C)");
  s->add_option("--foam-u", cmp.foamU, "OpenFOAM velocity (foamDictionary -value of U)");
  s->add_option("--foam-tau", cmp.foamTau, "OpenFOAM wall shear stress on the wall patch");
  s->add_option("--foam-nu", cmp.foamNu, "couette: OpenFOAM's nu field, for solvers without wallShearStress; tau = rho nu U/H");
  s->add_option("--csv", cmp.csv, "write position, OpenFOAM and semi-analytic velocity");
  s->add_option("--tol-u", cmp.tolU, "fail above this relative L2 velocity error");
  s->add_option("--tol-tau", cmp.tolTau, "fail above this wall shear stress error");
}

// the solid fraction to compare with, for the migration subcommands
void addMigration(CLI::App* s, Options& o) {
  addComparison(s, o);
  s->add_option("--foam-phi", o.foamPhi, "OpenFOAM solid fraction (foamDictionary -value of the phi field)");
  s->add_option("--tol-phi", o.tolPhi, "fail above this relative L2 solid fraction error");
  addPhiDilute(s, o);
}

void addCylinders(CLI::App* s, Options& o) {
  s->add_option("--Ri", o.Ri, "inner radius [m]")->required()->check(CLI::PositiveNumber);
  s->add_option("--Ro", o.Ro, "outer radius [m]")->required()->check(CLI::PositiveNumber);
  s->add_option("--omega", o.omega, "inner angular velocity [rad/s]")->required()->check(CLI::PositiveNumber);
}

// ---- channel --------------------------------------------------------------

CLI::App* addChannel(CLI::App& app, Options& o) {
  CLI::App* s = app.add_subcommand("channel", "plane Poiseuille flow, walls at y = 0 and 2h");
  addComparison(s, o);
  addPressureGradient(s, o)->required();
  addHalfWidth(s, o);
  return s;
}

int runChannel(const NessSunLaw& law, Options& o) {
  const ChannelProfile p(law, o.phi, o.G, o.h);
  std::printf("channel: phi %.4g, yield stress %.6g Pa, wall shear stress %.6g Pa, plug half-width %.4g m (%.1f%% of h)\n",
              o.phi, law.yieldStress(o.phi), p.wallShearStress(), p.plugHalfWidth(), 100.0 * p.plugHalfWidth() / o.h);
  describe(law, o.phi, p.shearRateAt(o.h), "at the wall");
  return compare(o.cmp, [&](double y) { return p.velocity(y); }, p.wallShearStress(), law.material().rho, "y", 0);
}

// ---- couette ---------------------------------------------------------------

CLI::App* addCouette(CLI::App& app, Options& o) {
  CLI::App* s = app.add_subcommand("couette", "planar Couette flow, top wall at y = H moving at U");
  addComparison(s, o);
  s->add_option("--U", o.Uw, "top wall speed [m/s]")->required()->check(CLI::PositiveNumber);
  s->add_option("--H", o.H, "gap [m]")->required()->check(CLI::PositiveNumber);
  return s;
}

int runCouette(const NessSunLaw& law, Options& o) {
  const double rho = law.material().rho, gd = o.Uw / o.H, tau = law.shearStress(o.phi, gd);
  std::printf("couette: phi %.4g, shear stress %.6g Pa (yield stress %.6g Pa)\n", o.phi, tau, law.yieldStress(o.phi));
  describe(law, o.phi, gd, "everywhere");
  if (!o.cmp.foamNu.empty()) {
    // uniform stress: tau = rho nu gammaDot in every cell
    const std::vector<double> nu = foamNumbers(fileText(o.cmp.foamNu));
    double worst = 0.0;
    for (double v : nu) worst = std::max(worst, std::fabs(rho * v * gd - tau) / tau);
    std::printf("shear stress rho nu U/H: worst relative error %.3e over %zu cells\n", worst, nu.size());
    if (!withinTolerance("shear stress", worst, o.cmp.tolTau)) return 1;
  }
  return compare(o.cmp, [&](double y) { return gd * y; }, tau, rho, "y", 0);
}

// ---- taylorCouette ---------------------------------------------------------

CLI::App* addTaylorCouette(CLI::App& app, Options& o) {
  CLI::App* s = app.add_subcommand("taylorCouette", "wide-gap Taylor-Couette, inner cylinder rotating");
  addComparison(s, o);
  addCylinders(s, o);
  return s;
}

int runTaylorCouette(const NessSunLaw& law, Options& o) {
  if (!(o.Ro > o.Ri)) throw std::runtime_error("--Ro must exceed --Ri");
  const TaylorCouetteProfile p(law, o.phi, o.Ri, o.Ro, o.omega);
  std::printf("taylorCouette: phi %.4g, inner wall stress %.6g Pa, yield stress %.6g Pa, torque %.6g N (per m), sheared band to r = %.5g m (%.1f%% of the gap)\n",
              o.phi, p.innerWallShearStress(), law.yieldStress(o.phi), p.torquePerLength(), p.bandEdge(),
              100.0 * (p.bandEdge() - o.Ri) / (o.Ro - o.Ri));
  o.cmp.radialComponent = 0;
  return compare(o.cmp, [&](double r) { return p.velocity(r); }, p.innerWallShearStress(), law.material().rho, "r", 0);
}

// ---- pipe, pipeCurve -------------------------------------------------------

// OpenFOAM's pipe, from its cell volumes V and velocities U: the flow rate
// pi R^2 <U>_V (the wedge's cross-section is R^2 tan(2.5 deg), so the volume
// average is the area average) and, given phi, the delivered solid fraction
// <phi U>_V / <U>_V
struct PipeThroughput {
  double flowRate = 0.0, delivered = 0.0;
};
PipeThroughput pipeThroughput(const Options& o, const std::vector<double>& phi) {
  const auto v = foamNumbers(fileText(o.foamV));
  const auto u = foamComponent(fileText(o.cmp.foamU), 0);
  if (v.size() != u.size()) throw std::runtime_error("--foam-v and --foam-u differ in length");
  if (!phi.empty() && phi.size() != v.size()) throw std::runtime_error("--foam-v and --foam-phi differ in length");
  double vu = 0.0, vt = 0.0, vpu = 0.0;
  for (size_t i = 0; i < v.size(); ++i) {
    vu += v[i] * u[i], vt += v[i];
    if (!phi.empty()) vpu += v[i] * phi[i] * u[i];
  }
  return {M_PI * o.R * o.R * vu / vt, phi.empty() ? 0.0 : vpu / vu};
}
/// prints OpenFOAM's flow rate against the semi-analytic Q; false where its
/// relative error is above tol (tol < 0: no check)
bool flowRateWithin(double qFoam, double Q, double tol) {
  const double err = std::fabs(qFoam - Q) / Q;
  std::printf("flow rate: OpenFOAM %.6g m3/s, semi-analytic %.6g m3/s, relative error %.3e\n", qFoam, Q, err);
  return withinTolerance("flow rate", err, tol);
}
void addFlowRateCheck(CLI::App* s, Options& o) {
  s->add_option("--foam-v", o.foamV, "OpenFOAM cell volumes (foamDictionary -value of V): Q = pi R^2 <U>_V");
  s->add_option("--tol-q", o.tolQ, "fail above this relative flow-rate error");
}

CLI::App* addPipe(CLI::App& app, Options& o) {
  CLI::App* s = app.add_subcommand("pipe", "pressure-driven pipe flow along x, wall at r = R (axisymmetric)");
  addComparison(s, o);
  addPressureGradient(s, o)->required();
  addPipeRadius(s, o);
  addFlowRateCheck(s, o);
  return s;
}

int runPipe(const NessSunLaw& law, Options& o) {
  const double R = o.R;
  const PipeProfile p(law, o.phi, o.G, R);
  const double Q = p.flowRate();
  std::printf("pipe: phi %.4g, dp/dx %.6g Pa/m, flow rate %.6g m3/s, yield stress %.6g Pa, wall shear stress %.6g Pa, plug radius %.4g m (%.1f%% of R)\n",
              o.phi, p.pressureGradient(), Q, law.yieldStress(o.phi), p.wallShearStress(), p.plugRadius(),
              100.0 * p.plugRadius() / R);
  describe(law, o.phi, p.shearRateAt(R), "at the wall");
  o.cmp.axial = true;
  int status = compare(o.cmp, [&](double r) { return p.velocity(r); }, p.wallShearStress(), law.material().rho, "r", 0);
  if (!o.foamV.empty() && !o.cmp.foamU.empty() &&
      !flowRateWithin(pipeThroughput(o, {}).flowRate, Q, o.tolQ) && status == 0)
    status = 1;
  return status;
}

CLI::App* addPipeCurve(CLI::App& app, Options& o) {
  CLI::App* s = app.add_subcommand("pipeCurve", "the pump curve: Delta p/L against Q in the pipe, one row per G");
  addMaterial(s, o);
  addPipeRadius(s, o);
  addPressureGradients(s, o);
  s->add_option("--csv", o.curveCsv, "write G, dpdx, Q, wall shear stress, plug radius");
  return s;
}

int runPipeCurve(const NessSunLaw& law, Options& o) {
  Csv csv("G,dpdx,Q,tauWall,rPlug");
  std::printf("pipeCurve: phi %.4g, R %.4g m, yield stress %.6g Pa\n%12s %14s %14s %12s\n", o.phi, o.R,
              law.yieldStress(o.phi), "G [m/s2]", "dp/dx [Pa/m]", "Q [m3/s]", "rPlug/R");
  for (double g : o.Gs) {
    const PipeProfile p(law, o.phi, g, o.R);
    csv.row({g, p.pressureGradient(), p.flowRate(), p.wallShearStress(), p.plugRadius()});
    std::printf("%12.6g %14.6g %14.6g %12.4f\n", g, p.pressureGradient(), p.flowRate(), p.plugRadius() / o.R);
  }
  csv.write(o.curveCsv);
  return 0;
}

// ---- channelMigration ------------------------------------------------------

CLI::App* addChannelMigration(CLI::App& app, Options& o) {
  CLI::App* s = app.add_subcommand("channelMigration",
                                   "steady shear-induced migration in the channel (suspension balance model), --phi the mean");
  addMigration(s, o);
  CLI::Option* g = addPressureGradient(s, o);
  o.flowRateOption = s->add_option("--flow-rate", o.flowRate,
                                   "instead of --G: the flow rate per unit depth [m^2/s] (a developing channel's "
                                   "inflow), G found to carry it")
                         ->check(CLI::PositiveNumber);
  g->excludes(o.flowRateOption);
  s->add_flag("--delivered", o.channelDelivered,
              "--phi is the delivered (flow-weighted) solid fraction, a developing channel's inflow; default: the "
              "mean over the gap, what a periodic channel holds");
  addHalfWidth(s, o);
  return s;
}

int runChannelMigration(const NessSunLaw& law, Options& o) {
  using Mean = ChannelMigrationProfile::Mean;
  const Mean mean = o.channelDelivered ? Mean::Delivered : Mean::Area;
  const double phi = o.phi, h = o.h;
  if (o.flowRateOption->count() > 0) {
    o.G = solveIncreasing([&](double g) { return ChannelMigrationProfile(law, phi, g, h, o.phiDilute, mean).flowRate(); },
                          o.flowRate, 1e-3, 1e-3, "channelMigration: the pressure gradient of --flow-rate");
    std::printf("channelMigration: G %.6g m/s2 carries the flow rate %.6g m2/s\n", o.G, o.flowRate);
  } else if (!(o.G > 0)) {
    throw std::runtime_error("channelMigration: give --G or --flow-rate");
  }
  const ChannelMigrationProfile p(law, phi, o.G, h, o.phiDilute, mean);
  if (law.coefficients().normalStress.constant())
    std::printf("channelMigration: mean phi %.4g, steady particle pressure P0 %.6g Pa, plug half-width %.4g m (%.1f%% of h)\n",
                phi, p.pressure(), p.plugHalfWidth(), 100.0 * p.plugHalfWidth() / h);
  else
    std::printf("channelMigration: mean phi %.4g, particle pressure %.6g Pa in the plug, %.6g Pa at the walls "
                "(the ratios vary with phi), plug half-width %.4g m (%.1f%% of h)\n",
                phi, p.pressure(), p.pressure(0.0), p.plugHalfWidth(), 100.0 * p.plugHalfWidth() / h);
  std::printf("  phi: centre %.5f, wall %.5f (phiC %.4g); U centre %.6g m/s\n", p.solidFraction(h),
              p.solidFraction(0.0), law.coefficients().phiC, p.velocity(h));
  describe(law, p.solidFraction(0.0), p.shearRateAt(h), "at the wall");
  return compareMigration(o.cmp, o.foamPhi, o.tolPhi, "y", [&](double y) { return p.solidFraction(y); },
                          [&](double y) { return p.velocity(y); });
}

// ---- taylorCouetteMigration ------------------------------------------------

CLI::App* addTaylorCouetteMigration(CLI::App& app, Options& o) {
  CLI::App* s = app.add_subcommand("taylorCouetteMigration",
                                   "steady shear-induced migration in wide-gap Taylor-Couette (suspension balance model), --phi the mean");
  addMigration(s, o);
  addCylinders(s, o);
  o.lambda2Option =
      s->add_option("--lambda2", o.lambda2,
                    "a constant gradient-direction normal stress ratio of the migration, (0, 2]; without it, the "
                    "ratios of --coeffs' NessSunCoeffs (defaults: Morris & Boulay's 0.8, 0.5)")
          ->check(CLI::Range(0.0, suspension::kLargestNormalStressRatio));
  return s;
}

int runTaylorCouetteMigration(const NessSunLaw& law, Options& o) {
  const double phi = o.phi, Ri = o.Ri, Ro = o.Ro;
  // the profile refuses Ro <= Ri, naming them
  const TaylorCouetteMigrationProfile p(law, phi, Ri, Ro, o.omega, o.phiDilute);
  const NormalStressRatios& q = law.coefficients().normalStress;
  const double phiC = law.coefficients().phiC;
  if (q.constant())
    std::printf("taylorCouetteMigration: mean phi %.4g, lambda2 %.4g: P(r) = %.6g Pa (r/Ri)^%.4g", phi, q.lambda2,
                p.innerPressure(), (1.0 - q.lambda2) / q.lambda2);
  else
    std::printf("taylorCouetteMigration: mean phi %.4g, lambda2(phi) %.4g at phiC (%.4g at phi %.4g), "
                "lambda3 %.4g at phiC: P %.6g Pa at Ri, %.6g Pa at Ro",
                phi, q.lambda2, normalStressRatios(q, phiC, q.lambdaPhiMin).lambda2, q.lambdaPhiMin, q.lambda3,
                p.pressure(Ri), p.pressure(Ro));
  std::printf(", inner wall stress %.6g Pa, torque %.6g N (per m), sheared band to r = %.5g m (%.1f%% of the gap)\n",
              p.innerWallShearStress(), p.torquePerLength(), p.bandEdge(), 100.0 * (p.bandEdge() - Ri) / (Ro - Ri));
  std::printf("  phi: inner wall %.5f, outer wall %.5f (phiC %.4g)\n", p.solidFraction(Ri), p.solidFraction(Ro), phiC);
  describe(law, p.solidFraction(Ri), p.shearRateAt(Ri), "at the inner wall");
  o.cmp.radialComponent = 0;
  return compareMigration(o.cmp, o.foamPhi, o.tolPhi, "r", [&](double r) { return p.solidFraction(r); },
                          [&](double r) { return p.velocity(r); });
}

// ---- pipeMigration, pipeMigrationCurve -------------------------------------

CLI::App* addPipeMigration(CLI::App& app, Options& o) {
  CLI::App* s = app.add_subcommand("pipeMigration",
                                   "steady shear-induced migration in the pipe (suspension balance model): the wall layer");
  addMigration(s, o);
  addPressureGradient(s, o)->required();
  addPipeRadius(s, o);
  s->add_flag("--delivered", o.delivered,
              "--phi is the delivered (flow-weighted) solid fraction, as a pump delivers it; default: the area mean, "
              "what a periodic pipe holds");
  addFlowRateCheck(s, o);
  s->add_option("--tol-delivered", o.tolDelivered,
                "fail where OpenFOAM's delivered phi <phi U>_V/<U>_V is further than this from the semi-analytic one");
  return s;
}

int runPipeMigration(const NessSunLaw& law, Options& o) {
  using Mean = PipeMigrationProfile::Mean;
  const double phi = o.phi, R = o.R;
  const PipeMigrationProfile p(law, phi, o.G, R, o.delivered ? Mean::Delivered : Mean::Area, o.phiDilute);
  std::printf("pipeMigration: %s phi %.4g (area mean %.7f, delivered %.7f), dp/dx %.6g Pa/m, flow rate %.6g m3/s, "
              "plug radius %.4g m (%.1f%% of R)\n",
              o.delivered ? "delivered" : "mean", phi, p.areaMeanSolidFraction(), p.deliveredSolidFraction(),
              p.pressureGradient(), p.flowRate(), p.plugRadius(), 100.0 * p.plugRadius() / R);
  std::printf("  phi: axis %.5f, wall %.5f (phiC %.4g); P at the plug edge %.6g Pa, at the wall %.6g Pa; "
              "wall layer (phi below %.4g) %.4g m thick\n",
              p.solidFraction(0.0), p.solidFraction(R), law.coefficients().phiC, p.edgePressure(), p.pressure(R), phi,
              wallLayer(p, phi, R));
  describe(law, p.solidFraction(R), p.shearRateAt(R), "at the wall");
  o.cmp.axial = true;
  int status = compareMigration(o.cmp, o.foamPhi, o.tolPhi, "r", [&](double r) { return p.solidFraction(r); },
                                [&](double r) { return p.velocity(r); });
  if (o.foamV.empty() || o.cmp.foamU.empty() || o.foamPhi.empty()) return status;
  // what the pump sees: the flow rate and the solid fraction delivered
  const PipeThroughput foam = pipeThroughput(o, foamNumbers(fileText(o.foamPhi)));
  const bool okQ = flowRateWithin(foam.flowRate, p.flowRate(), o.tolQ);
  const double errDelivered = std::fabs(foam.delivered - p.deliveredSolidFraction());
  std::printf("delivered phi: OpenFOAM %.6f, semi-analytic %.6f, difference %.3e\n", foam.delivered,
              p.deliveredSolidFraction(), errDelivered);
  const bool okDelivered = withinTolerance("delivered phi", errDelivered, o.tolDelivered);
  return okQ && okDelivered ? status : std::max(status, 1);
}

CLI::App* addPipeMigrationCurve(CLI::App& app, Options& o) {
  CLI::App* s = app.add_subcommand("pipeMigrationCurve",
                                   "the pump curve with the developed wall layer: Delta p/L against Q at the delivered "
                                   "--phi, beside the uniform-phi curve, one row per G");
  addMaterial(s, o);
  addPipeRadius(s, o);
  addPressureGradients(s, o);
  s->add_option("--csv", o.curveCsv, "write the rows (G, dpdx, Q, Q uniform, the uniform pressure gradient at Q, the layer)");
  addPhiDilute(s, o);
  return s;
}

int runPipeMigrationCurve(const NessSunLaw& law, Options& o) {
  const double phi = o.phi, R = o.R;
  Csv csv("G,dpdx,Q,Quniform,GuniformAtQ,pressureRatio,phiWall,layer,rPlug,phiAreaMean");
  std::printf("pipeMigrationCurve: delivered phi %.4g, R %.4g m: the developed wall layer against uniform phi\n"
              "%10s %12s %12s %12s %10s %9s %10s %8s %9s\n",
              phi, R, "G [m/s2]", "dp/dx[Pa/m]", "Q [m3/s]", "Q uniform", "dp ratio", "phi wall", "layer [m]",
              "rPlug/R", "phi held");
  for (double g : o.Gs) {
    const PipeMigrationProfile p(law, phi, g, R, PipeMigrationProfile::Mean::Delivered, o.phiDilute);
    const double Q = p.flowRate(), Qu = PipeProfile(law, phi, g, R).flowRate();
    // the uniform suspension's pressure gradient for the same flow rate
    const double Gu = solveIncreasing([&](double x) { return PipeProfile(law, phi, x, R).flowRate(); }, Q, g, g,
                                      "pipeMigrationCurve: the uniform pressure gradient");
    const double layer = wallLayer(p, phi, R);
    csv.row({g, p.pressureGradient(), Q, Qu, Gu, g / Gu, p.solidFraction(R), layer, p.plugRadius(),
             p.areaMeanSolidFraction()});
    std::printf("%10.4g %12.6g %12.6g %12.6g %10.4f %9.5f %10.4g %8.4f %9.5f\n", g, p.pressureGradient(), Q, Qu, g / Gu,
                p.solidFraction(R), layer, p.plugRadius() / R, p.areaMeanSolidFraction());
  }
  std::printf("dp ratio: the pressure drop with the layer over the uniform suspension's at the same flow rate\n");
  csv.write(o.curveCsv);
  return 0;
}

// ---- slump -----------------------------------------------------------------

CLI::App* addSlump(CLI::App& app, Options& o) {
  CLI::App* s = app.add_subcommand("slump", "a cylinder released on a plate (axis along y): its shape at rest, spread and slump regimes");
  addMaterial(s, o);
  s->add_option("--R0", o.R0, "radius of the cylinder [m]")->required()->check(CLI::PositiveNumber);
  s->add_option("--H0", o.H0, "height of the cylinder [m]")->required()->check(CLI::PositiveNumber);
  s->add_option("--g", o.gravity, "gravity [m/s^2]")->check(CLI::PositiveNumber)->capture_default_str();
  s->add_option("--foam-c", o.foamC, "OpenFOAM cell centres (foamDictionary -value of C)");
  s->add_option("--foam-alpha", o.foamAlpha, "OpenFOAM's phase fraction of the suspension (foamDictionary -value)");
  s->add_option("--csv", o.shapeCsv, "write r, OpenFOAM's height h(r) and the spread regime's");
  s->add_option("--regime", o.regime, "the formula --tol applies to: spread (front radius) or slump (s/H0, von Mises)")
      ->check(CLI::IsMember({"spread", "slump"}))
      ->capture_default_str();
  s->add_option("--tol", o.tolShape, "fail above this relative error of the --regime quantity");
  s->add_option("--tol-volume", o.tolVolume, "fail when OpenFOAM's volume of the phase is further than this (relative) from the cylinder's");
  return s;
}

int runSlump(const NessSunLaw& law, Options& o) {
  const double phi = o.phi, H0 = o.H0;
  const double tauY = law.yieldStress(phi);
  if (!(tauY > 0)) throw std::runtime_error("no yield stress at this phi (phi <= phiC): nothing comes to rest");
  const SlumpPrediction p(tauY, law.material().rho, o.gravity, o.R0, H0);
  const double R = p.spreadRadius(), sMises = p.slump(std::sqrt(3.0)), sTresca = p.slump(2.0);
  std::printf("slump: phi %.4g, yield stress %.6g Pa, rho %.6g kg/m3, volume %.6g m3, t = tau_y/(rho g H0) %.4g\n", phi,
              tauY, law.material().rho, p.volume(), p.dimensionlessYieldStress());
  std::printf("  spread regime: radius %.6g m, height at the axis %.6g m (h/R %.3f)\n", R, p.spreadHeight(0.0),
              p.spreadHeight(0.0) / R);
  std::printf("  slump regime: s/H0 %.6g (von Mises, sqrt(3) tau_y), %.6g (Tresca, Pashias' 2 tau_y)\n", sMises, sTresca);
  if (o.foamC.empty() || o.foamAlpha.empty()) return 0;
  const Shape s = measureShape(fileText(o.foamC), fileText(o.foamAlpha));
  const double sFoam = 1.0 - s.axisHeight / H0;
  const double errR = std::fabs(s.frontRadius - R) / R;
  const double errS = sMises > 0 ? std::fabs(sFoam - sMises) / sMises : std::fabs(sFoam - sMises);
  const double volumeChange = s.volume / p.volume() - 1.0;
  std::printf("OpenFOAM: front radius %.6g m, height at the axis %.6g m, s/H0 %.6g, volume %.6g m3 (%+.2e of the cylinder's)\n",
              s.frontRadius, s.axisHeight, sFoam, s.volume, volumeChange);
  std::printf("spread radius: OpenFOAM %.6g m, formula %.6g m, relative error %.3e\n", s.frontRadius, R, errR);
  std::printf("slump: OpenFOAM s/H0 %.6g, formula (von Mises) %.6g, relative error %.3e\n", sFoam, sMises, errS);
  Csv csv("r,h_openfoam,h_spread");
  for (size_t i = 0; i < s.r.size(); ++i) csv.row({s.r[i], s.h[i], p.spreadHeight(s.r[i])});
  csv.write(o.shapeCsv);
  const bool shapeOk = withinTolerance(o.regime == "spread" ? "spread radius" : "slump",
                                       o.regime == "spread" ? errR : errS, o.tolShape);
  const bool volumeOk = withinTolerance("volume", std::fabs(volumeChange), o.tolVolume);
  return shapeOk && volumeOk ? 0 : 1;
}

// The law of --coeffs (rho as the model reads it: NessSunCoeffs', else the
// enclosing dictionary's, the VOF phase's or the file's top level), with
// taylorCouetteMigration's --lambda2 as a constant ratio where given
NessSunLaw lawOf(const Options& o) {
  const std::string& transport = fileText(o.coeffsFile);
  const auto entries = foamEntries(transport, "NessSunCoeffs");
  NessSunCoefficients coefficients = coefficientsFromEntries(entries);
  if (o.lambda2Option && o.lambda2Option->count() > 0) {
    if (!(o.lambda2 > 0.0)) throw std::runtime_error("--lambda2 must be > 0, got " + std::to_string(o.lambda2));
    coefficients.normalStress = NormalStressRatios{};
    coefficients.normalStress.lambda2 = o.lambda2;  // constant: lambda3 does not enter
  }
  return NessSunLaw(coefficients, materialFromEntries(entries, foamEntries(transport, o.phase),
                                                      o.phase.empty() ? "the file" : o.phase));
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Semi-analytic profiles of the Ness-Sun law for the tutorials' flows"};
  app.require_subcommand(1);
  Options o;
  const std::vector<std::pair<CLI::App*, Run>> subcommands = {
      {addChannel(app, o), runChannel},
      {addCouette(app, o), runCouette},
      {addTaylorCouette(app, o), runTaylorCouette},
      {addPipe(app, o), runPipe},
      {addPipeCurve(app, o), runPipeCurve},
      {addChannelMigration(app, o), runChannelMigration},
      {addTaylorCouetteMigration(app, o), runTaylorCouetteMigration},
      {addPipeMigration(app, o), runPipeMigration},
      {addPipeMigrationCurve(app, o), runPipeMigrationCurve},
      {addSlump(app, o), runSlump},
  };
  CLI11_PARSE(app, argc, argv);
  try {
    const NessSunLaw law = lawOf(o);
    for (const auto& [command, run] : subcommands)
      if (command->parsed()) return run(law, o);
  } catch (const std::exception& e) {
    std::cerr << "suspensionProfiles: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
