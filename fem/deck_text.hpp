#pragma once
// Text helpers shared by the deck readers (fem/bulk_data_cards.cpp,
// fem/abaqus_reader.cpp, fem/nastran_reader.cpp).
#include <cctype>
#include <sstream>
#include <string>
#include <vector>

namespace fmbd::fem {

/// `s` without leading and trailing white space.
inline std::string trim_blanks(const std::string& s) {
  size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return s.substr(a, b - a);
}

/// The comma-separated fields of `s`, trimmed; a trailing comma ends with an
/// empty field.
inline std::vector<std::string> split_commas(const std::string& s) {
  std::vector<std::string> out;
  std::string tok;
  std::istringstream in(s);
  while (std::getline(in, tok, ',')) out.push_back(trim_blanks(tok));
  if (!s.empty() && s.back() == ',') out.push_back("");
  return out;
}

/// `s` in upper case (ASCII): deck keywords and names compare so.
inline std::string upper_case(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace fmbd::fem
