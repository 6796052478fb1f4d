#include "truelight/raster_gl/fragment_outputs.hpp"

#include <cctype>
#include <set>

namespace truelight::raster_gl {

namespace {

bool isIdentifierChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_';
}

// Identifiers and numbers as one token each, every other non-blank character alone; comments and
// preprocessor lines dropped.
std::vector<std::string> tokenize(std::string_view text) {
  std::vector<std::string> tokens;
  bool lineStart = true;
  for (std::size_t i = 0; i < text.size();) {
    const char c = text[i];
    if (c == '\n') {
      lineStart = true;
      ++i;
    } else if (std::isspace(static_cast<unsigned char>(c)) != 0) {
      ++i;
    } else if (text.compare(i, 2, "//") == 0 || (lineStart && c == '#')) {
      // A directive (or a comment) runs to the end of the line; a backslash continues it.
      while (i < text.size() && text[i] != '\n') i += text[i] == '\\' ? 2 : 1;
    } else if (text.compare(i, 2, "/*") == 0) {
      const std::size_t end = text.find("*/", i + 2);
      i = end == std::string_view::npos ? text.size() : end + 2;
    } else if (isIdentifierChar(c)) {
      std::size_t end = i;
      while (end < text.size() && isIdentifierChar(text[end])) ++end;
      tokens.emplace_back(text.substr(i, end - i));
      lineStart = false;
      i = end;
    } else {
      tokens.emplace_back(1, c);
      lineStart = false;
      ++i;
    }
  }
  return tokens;
}

bool isNumber(const std::string& token) {
  return !token.empty() && std::isdigit(static_cast<unsigned char>(token[0])) != 0;
}

int arraySizeAt(const std::vector<std::string>& d, std::size_t& i) {
  if (i >= d.size() || d[i] != "[") return 0;
  const int size = i + 2 < d.size() && isNumber(d[i + 1]) && d[i + 2] == "]"
                       ? std::stoi(d[i + 1], nullptr, 0)
                       : -1;
  while (i < d.size() && d[i] != "]") ++i;
  ++i;
  return size;
}

// The outputs of one global declaration (its tokens at parenthesis depth 0, `;` excluded).
void outputsOf(const std::vector<std::string>& d, std::vector<FragmentOutput>& outputs) {
  static const std::set<std::string> kQualifiers = {"flat",     "smooth",    "noperspective",
                                                    "centroid", "invariant", "highp",
                                                    "mediump",  "lowp",      "precise"};
  std::size_t i = 0;
  while (i < d.size() && d[i] != "out") ++i;
  if (i == d.size()) return;
  ++i;
  while (i < d.size() && kQualifiers.count(d[i]) != 0) ++i;
  if (i >= d.size()) return;
  ++i;  // the type
  const int typeArray = arraySizeAt(d, i);
  while (i < d.size()) {
    FragmentOutput output;
    output.name = d[i++];
    const int ownArray = arraySizeAt(d, i);
    output.arraySize = ownArray != 0 ? ownArray : typeArray;
    if (!output.name.empty() && isIdentifierChar(output.name[0])) outputs.push_back(output);
    while (i < d.size() && d[i] != ",") ++i;
    ++i;
  }
}

}  // namespace

std::vector<FragmentOutput> declaredFragmentOutputs(std::string_view source) {
  std::vector<FragmentOutput> outputs;
  std::vector<std::string> declaration;  // tokens of the current global declaration
  int parens = 0, braces = 0;
  bool sawParens = false;  // a function's signature, whose body ends the declaration
  for (const std::string& token : tokenize(source)) {
    if (token == "{") {
      ++braces;
    } else if (token == "}") {
      if (--braces == 0 && sawParens) {
        declaration.clear();
        sawParens = false;
      }
    } else if (braces > 0) {
      continue;  // a body or a struct/block's members
    } else if (token == "(") {
      ++parens;
      sawParens = sawParens || declaration.empty() || declaration.back() != "layout";
    } else if (token == ")") {
      --parens;
    } else if (token == ";" && parens == 0) {
      outputsOf(declaration, outputs);
      declaration.clear();
      sawParens = false;
    } else if (parens == 0) {
      declaration.push_back(token);
    }
  }
  return outputs;
}

}  // namespace truelight::raster_gl
