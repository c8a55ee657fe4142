// Minimal readers of OpenFOAM text, plain C++: what the tutorials hand to
// suspensionProfiles and the coefficient files demShear fit writes: the
// text that `foamDictionary -value` prints for a field entry ("uniform
// (1 2 3)", "nonuniform List<vector> 2((1 2 3)(4 5 6))", scalar lists
// likewise) and the flat "key value;" entries of an expanded coefficients
// dictionary (`foamDictionary -entry NessSunCoeffs -expand`).
#ifndef SUSPENSION_RHEOLOGY_COEFFICIENT_FILES_FOAM_TEXT_HPP
#define SUSPENSION_RHEOLOGY_COEFFICIENT_FILES_FOAM_TEXT_HPP

#include <array>
#include <cctype>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace suspension {

inline std::string readText(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// All numbers of a field entry's value, in order, after the list size (for
/// nonuniform lists) or after "uniform". Vectors come out flattened.
inline std::vector<double> foamNumbers(const std::string& text) {
  std::string t = text;
  const bool nonuniform = t.find("nonuniform") != std::string::npos;
  size_t pos = 0;
  if (nonuniform) {
    const size_t afterType = t.find("List<") == std::string::npos ? 0 : t.find('>') + 1;
    const size_t brace = t.find('{', afterType);
    const size_t paren = t.find('(', afterType);
    if (brace != std::string::npos && (paren == std::string::npos || brace < paren)) {
      // "N{value}": a list of N equal entries
      const long n = std::stol(t.substr(afterType, brace - afterType));
      std::vector<double> one = foamNumbers("uniform " + t.substr(brace + 1, t.find('}', brace) - brace - 1));
      std::vector<double> v;
      for (long k = 0; k < n; ++k) v.insert(v.end(), one.begin(), one.end());
      return v;
    }
    // skip "nonuniform List<type> N" up to the opening parenthesis
    pos = paren;
    if (pos == std::string::npos) throw std::runtime_error("cannot read field values: " + t.substr(0, 80));
  } else {
    pos = t.find("uniform");
    pos = (pos == std::string::npos) ? 0 : pos + 7;
  }
  for (size_t i = pos; i < t.size(); ++i)
    if (t[i] == '(' || t[i] == ')' || t[i] == ';') t[i] = ' ';
  std::istringstream in(t.substr(pos));
  std::vector<double> v;
  std::string tok;
  while (in >> tok) v.push_back(std::stod(tok));
  return v;
}

/// The x, y and z components of a vector field's values, from one parse
inline std::array<std::vector<double>, 3> foamComponents(const std::string& text) {
  const std::vector<double> n = foamNumbers(text);
  if (n.size() % 3 != 0) throw std::runtime_error("not a vector list: " + text.substr(0, 80));
  std::array<std::vector<double>, 3> out;
  for (size_t i = 0; i < n.size(); ++i) out[i % 3].push_back(n[i]);
  return out;
}

/// The x, y or z components (component 0, 1, 2) of a vector field's values
inline std::vector<double> foamComponent(const std::string& text, int component) {
  return foamComponents(text)[component];
}

/// Flat "key value;" pairs of the sub-dictionary `block` (e.g.
/// NessSunCoeffs) of a dictionary printed by `foamDictionary -expand`, or of
/// the whole text if it has no such block. Comments and nested
/// sub-dictionaries are skipped; "key [dims] value;" gives value.
inline std::map<std::string, std::string> foamEntries(const std::string& text,
                                                      const std::string& block = "") {
  // strip // comments
  std::string t;
  for (size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '/' && i + 1 < text.size() && text[i + 1] == '/') {
      while (i < text.size() && text[i] != '\n') ++i;
    }
    if (i < text.size()) t += text[i];
  }
  size_t begin = 0, end = t.size();
  if (!block.empty()) {
    size_t k = t.find(block);
    while (k != std::string::npos) {
      const size_t after = t.find_first_not_of(" \t\r\n", k + block.size());
      if (after != std::string::npos && t[after] == '{') break;
      k = t.find(block, k + 1);
    }
    if (k == std::string::npos) throw std::runtime_error("no sub-dictionary " + block);
    begin = t.find('{', k) + 1;
    int depth = 1;
    for (end = begin; end < t.size() && depth > 0; ++end) {
      if (t[end] == '{') ++depth;
      if (t[end] == '}') --depth;
    }
    --end;
  }
  std::map<std::string, std::string> m;
  std::string stmt;
  int depth = 0;
  for (size_t i = begin; i < end; ++i) {
    const char ch = t[i];
    if (ch == '{') { ++depth; stmt.clear(); continue; }
    if (ch == '}') { --depth; stmt.clear(); continue; }
    if (depth > 0) continue;
    if (ch != ';') { stmt += ch; continue; }
    std::istringstream s(stmt);
    std::string key, value, tok;
    if (s >> key) {
      while (s >> tok) value = tok;
      m[key] = value;
    }
    stmt.clear();
  }
  return m;
}

/// The first keyword given twice at the top level of a dictionary text (an
/// #include'd coefficients file: OpenFOAM keeps the last silently), with the
/// lines of both; key empty if none. // and /* */ comments, sub-dictionaries
/// and #directives are skipped.
struct RepeatedEntry {
  std::string key;
  int firstLine = 0, secondLine = 0;
};

inline RepeatedEntry repeatedEntry(const std::string& text) {
  RepeatedEntry r;
  std::map<std::string, int> seen;
  int line = 1, depth = 0;
  bool atKey = true;      // the next word starts a statement
  bool directive = false; // a #directive's statement ends with its line
  std::string word;
  int wordLine = 1;
  auto endWord = [&]() {
    if (word.empty()) return;
    if (atKey && depth == 0) {
      if (word[0] == '#') {
        directive = true;
      } else if (r.key.empty()) {
        const auto it = seen.find(word);
        if (it != seen.end()) {
          r.key = word;
          r.firstLine = it->second;
          r.secondLine = wordLine;
        } else {
          seen[word] = wordLine;
        }
      }
    }
    atKey = false;
    word.clear();
  };
  for (size_t i = 0; i < text.size(); ++i) {
    const char ch = text[i];
    if (ch == '/' && i + 1 < text.size() && (text[i + 1] == '/' || text[i + 1] == '*')) {
      endWord();
      const bool block = text[i + 1] == '*';
      for (i += 2; i < text.size(); ++i) {
        if (!block && text[i] == '\n') break;
        if (block && text[i] == '*' && i + 1 < text.size() && text[i + 1] == '/') {
          ++i;
          break;
        }
        if (text[i] == '\n') ++line;
      }
      if (!block) --i;  // the newline ends the line below
      continue;
    }
    if (std::isspace(static_cast<unsigned char>(ch))) {
      endWord();
      if (ch == '\n') {
        ++line;
        if (directive) {
          atKey = true;
          directive = false;
        }
      }
      continue;
    }
    if (ch == ';' || ch == '{' || ch == '}') {
      endWord();
      depth += ch == '{' ? 1 : ch == '}' ? -1 : 0;
      atKey = true;
      continue;
    }
    if (word.empty()) wordLine = line;
    word += ch;
  }
  endWord();
  return r;
}

}  // namespace suspension

#endif
