// flowcurve.csv, the table `demShear sweep` writes (one row per state point,
// the mean over its seeds) and `fit`, `verify`, `curve` and the tutorials'
// plots read by column name: its columns, each declared once, in the file's
// order, with what they hold. The writer fills a row indexed by Col, so the
// header and the values cannot fall out of step.
#ifndef DEMSHEAR_IO_FLOW_CURVE_TABLE_HPP
#define DEMSHEAR_IO_FLOW_CURVE_TABLE_HPP

#include <array>
#include <cstddef>
#include <string>

namespace demShear::flowCurve {

enum Col : std::size_t {
  Phi, GammaDotHat, EtaHat, St, Seeds,
  SigmaXY, SigmaXYErr, SigmaXYContact, SigmaXYFluid, SigmaXYKinetic,
  P, PErr, PContact, PFluid, PKinetic,
  Mu, EtaS, FabricA12Contact, FabricA12Lubrication, CorrelationLength,
  SigmaXYrxFy, SigmaXYryFx, CoordinationNumber, SpinOverFlowRotation, DissipationImbalance,
  N1, N1Err, N1Contact, N1Fluid, N1Kinetic, N2, N2Err, N2Contact, N2Fluid, N2Kinetic,
  Lambda2, Lambda2Err, Lambda3, Lambda3Err,
  Count
};

struct Column {
  const char* name;  ///< the header
  const char* help;  ///< what it holds (stresses in units of kn/d)
};

inline constexpr std::array<Column, Count> columns = {{
    {"phi", "solid fraction"},
    {"gammaDotHat", "shear rate gammaDot sqrt(rho d^3/kn)"},
    {"etaHat", "fluid viscosity etaF/sqrt(kn rho d)"},
    {"St", "Stokes number gammaDotHat/etaHat (NaN when etaHat = 0)"},
    {"seeds", "runs averaged"},
    {"sigmaXY", "shear stress, mean over the seeds"},
    {"sigmaXY_err", "its error: the seeds' scatter or their block errors, the larger (NaN: not measured)"},
    {"sigmaXY_contact", "contact part of sigmaXY"},
    {"sigmaXY_fluid", "lubrication part of sigmaXY"},
    {"sigmaXY_kinetic", "kinetic (velocity fluctuation) part of sigmaXY"},
    {"P", "pressure"},
    {"P_err", "its error, as sigmaXY_err"},
    {"P_contact", "contact part of P"},
    {"P_fluid", "lubrication part of P"},
    {"P_kinetic", "kinetic part of P"},
    {"mu", "stress ratio sigmaXY/P"},
    {"etaS", "relative viscosity sigmaXY/(etaHat gammaDotHat) (NaN when etaHat = 0)"},
    {"fabricA12_contact", "contact fabric A12"},
    {"fabricA12_lubrication", "lubrication fabric A12"},
    {"correlationLength", "velocity correlation length xi / d (eq. 5)"},
    {"sigmaXY_rxFy", "shear stress from the r_x F_y products"},
    {"sigmaXY_ryFx", "shear stress from the r_y F_x products"},
    {"coordinationNumber", "mean contacts per particle"},
    {"spinOverFlowRotation", "mean spin over the flow's rotation -gammaDot/2"},
    {"dissipationImbalance", "relative imbalance of power in and dissipated"},
    {"N1", "first normal stress difference sigma_xx - sigma_yy (tension positive; x flow, y gradient, z vorticity)"},
    {"N1_err", "its error, as sigmaXY_err"},
    {"N1_contact", "contact part of N1"},
    {"N1_fluid", "lubrication part of N1"},
    {"N1_kinetic", "kinetic part of N1"},
    {"N2", "second normal stress difference sigma_yy - sigma_zz"},
    {"N2_err", "its error, as sigmaXY_err"},
    {"N2_contact", "contact part of N2"},
    {"N2_fluid", "lubrication part of N2"},
    {"N2_kinetic", "kinetic part of N2"},
    {"lambda2", "suspension balance model ratio sigma_yy/sigma_xx of the whole (particle) stress"},
    {"lambda2_err", "its error, as sigmaXY_err"},
    {"lambda3", "suspension balance model ratio sigma_zz/sigma_xx"},
    {"lambda3_err", "its error, as sigmaXY_err"},
}};

inline const char* name(Col c) { return columns[c].name; }

/// The header line (without the newline)
inline std::string header() {
  std::string h;
  for (const Column& c : columns) h += (h.empty() ? "" : ",") + std::string(c.name);
  return h;
}

}  // namespace demShear::flowCurve

#endif
