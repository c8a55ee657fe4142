#include "RheometerData.hpp"

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "NessSunSchema.hpp"

namespace demShear {

namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream s(line);
  for (std::string f; std::getline(s, f, ',');) {
    const auto a = f.find_first_not_of(" \t\r"), b = f.find_last_not_of(" \t\r");
    out.push_back(a == std::string::npos ? "" : f.substr(a, b - a + 1));
  }
  if (!line.empty() && line.back() == ',') out.push_back("");  // a last field left empty
  return out;
}

// the columns, each declared once: name, unit (for messages), required
struct DataColumn {
  const char* name;
  const char* unit;
  bool required;
};
const DataColumn kColumns[] = {{"phi", "", true},        {"gammaDot", " [1/s]", true}, {"sigma", " [Pa]", true},
                               {"P", " [Pa]", false},     {"sigma_err", " [Pa]", false}, {"P_err", " [Pa]", false},
                               {"N1", " [Pa]", false},    {"N2", " [Pa]", false}};

const DataColumn* dataColumn(const std::string& name) {
  for (const DataColumn& c : kColumns)
    if (name == c.name) return &c;
  return nullptr;
}

std::string columnList(bool requiredOnly, bool withUnits) {
  std::string all;
  for (const DataColumn& c : kColumns)
    if (c.required || !requiredOnly) all += (all.empty() ? "" : ", ") + std::string(c.name) + (withUnits ? c.unit : "");
  return all;
}

// the material's keys as the header and the flags name them
struct MaterialKey {
  const char* key;
  const char* flag;
  const char* help;
};
const MaterialKey kMaterial[] = {{"d", "d", "particle diameter [m]"},
                                 {"rho", "rho", "density [kg/m3]"},
                                 {"kn", "kn", "contact stiffness [N/m]"},
                                 {"etaFluid", "eta-fluid", "fluid viscosity [Pa s]"}};

const MaterialKey* materialKey(const std::string& key) {
  for (const MaterialKey& m : kMaterial)
    if (key == m.key) return &m;
  return nullptr;
}

}  // namespace

std::string rheometerColumns() { return columnList(false, true) + " (required: " + columnList(true, false) + ")"; }

std::vector<FlowPoint> readRheometerData(const std::string& path, const DataMaterial& flags,
                                         suspension::SuspensionMaterial& material) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  auto fail = [&](int line, const std::string& what) {
    throw std::runtime_error(path + ":" + std::to_string(line) + ": " + what);
  };
  // the header lines "# key value" of the material
  std::map<std::string, double> header;
  std::string line;
  int lineNo = 0;
  while (std::getline(in, line)) {
    ++lineNo;
    if (line.empty() || line[0] != '#') break;
    std::stringstream s(line.substr(1));
    std::string key, value;
    s >> key >> value;
    const MaterialKey* mk = materialKey(key);
    if (!mk) continue;  // a comment
    double v;
    if (!suspension::parseNumber(value, v) || !(v > 0) || !std::isfinite(v))
      fail(lineNo, key + " must be a number > 0 (" + mk->help + "), got '" + value + "'");
    if (header.count(key)) fail(lineNo, key + " is given twice");
    header[key] = v;
  }
  auto pick = [&](const std::string& key, double flag) {
    const MaterialKey& mk = *materialKey(key);
    const auto it = header.find(key);
    if (it != header.end() && flag > 0 && it->second != flag)
      throw std::runtime_error(path + ": " + key + " " + std::to_string(it->second) + " in the file differs from --" +
                               mk.flag + " " + std::to_string(flag));
    const double v = it != header.end() ? it->second : flag;
    if (!(v > 0))
      throw std::runtime_error(path + ": the material's " + key + " (" + mk.help + ") is missing: give it as a line '# " +
                               key + " VALUE' at the top of the file or as --" + mk.flag);
    return v;
  };
  material.d = pick("d", flags.d);
  material.rho = pick("rho", flags.rho);
  material.kn = pick("kn", flags.kn);
  material.etaF = pick("etaFluid", flags.etaF);

  // the column header (the first line that is not a comment)
  const std::vector<std::string> head = split(line);
  const int headLine = lineNo;
  std::map<std::string, std::size_t> col;
  for (std::size_t k = 0; k < head.size(); ++k) {
    if (!dataColumn(head[k]))
      fail(headLine, "unknown column '" + head[k] + "' (allowed: " + columnList(false, true) +
                         "; SI units, named without them)");
    if (col.count(head[k])) fail(headLine, "column " + head[k] + " given twice");
    col[head[k]] = k;
  }
  for (const DataColumn& c : kColumns)
    if (c.required && !col.count(c.name))
      fail(headLine, std::string("no column ") + c.name + " (needed: " + columnList(true, false) + ")");

  const double t0 = material.timeScale(), stress = material.stressScale(), etaHat = material.etaHat();
  std::vector<FlowPoint> out;
  std::map<std::pair<double, double>, int> seen;
  while (std::getline(in, line)) {
    ++lineNo;
    if (line.empty() || line[0] == '#') continue;
    const std::vector<std::string> f = split(line);
    if (f.size() != head.size())
      fail(lineNo, std::to_string(f.size()) + " values for " + std::to_string(head.size()) + " columns");
    auto value = [&](const std::string& name, bool positive) {
      const auto it = col.find(name);
      // an optional column may be left empty in a row (P not measured there)
      if (it == col.end() || (f[it->second].empty() && !dataColumn(name)->required)) return std::nan("");
      double v;
      if (!suspension::parseNumber(f[it->second], v) || !std::isfinite(v))
        fail(lineNo, name + " is not a finite number: '" + f[it->second] + "'");
      if (positive && !(v > 0)) fail(lineNo, name + " must be > 0, got " + f[it->second]);
      return v;
    };
    const double phi = value("phi", true), g = value("gammaDot", true), s = value("sigma", true);
    const double P = value("P", true), se = value("sigma_err", false), pe = value("P_err", false);
    const double N1 = value("N1", false), N2 = value("N2", false);
    if (!(phi < 0.74)) fail(lineNo, "phi must lie in (0, 0.74), got " + f[col["phi"]]);
    const auto [it, fresh] = seen.insert({{phi, g}, lineNo});
    if (!fresh)
      fail(lineNo, "the state point phi " + f[col["phi"]] + ", gammaDot " + f[col["gammaDot"]] +
                       " is already on line " + std::to_string(it->second) + " (average repeated measurements into one row)");
    FlowPoint p{phi, g * t0, etaHat, s / stress, se / stress, P / stress, pe / stress, NAN};
    // the normal stress ratios from P, N1 and N2 (tension positive, x flow,
    // y gradient, z vorticity; P = -tr(sigma)/3): sigma_xx = -P + (2 N1 +
    // N2)/3, sigma_yy = -P + (N2 - N1)/3, sigma_zz = -P - (N1 + 2 N2)/3
    if (!std::isnan(N1) && !std::isnan(N2)) {
      if (std::isnan(P)) fail(lineNo, "N1 and N2 need P in the same row (the ratios are sigma_yy/sigma_xx, sigma_zz/sigma_xx)");
      const double xx = -P + (2 * N1 + N2) / 3, yy = -P + (N2 - N1) / 3, zz = -P - (N1 + 2 * N2) / 3;
      p.lambda2 = yy / xx, p.lambda3 = zz / xx;
    }
    out.push_back(p);
  }
  if (out.empty()) throw std::runtime_error(path + ": no data rows: the table is empty");
  return out;
}

}  // namespace demShear
