// read_bulk_data: NASTRAN bulk data lines -> cards (see fem/bulk_data_cards.hpp).
#include "fem/bulk_data_cards.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <sstream>

#include "core/errors.hpp"
#include "core/files.hpp"
#include "fem/deck_text.hpp"

namespace fmbd::fem {
namespace {

constexpr int kMaxIncludeDepth = 32;

bool starts_with_word(const std::string& upper_trimmed, const std::string& word) {
  return upper_trimmed.rfind(word, 0) == 0 &&
         (upper_trimmed.size() == word.size() || !std::isalnum(static_cast<unsigned char>(upper_trimmed[word.size()])));
}

struct Reader {
  BulkData data;
  std::vector<std::string> stack;  // files being read (INCLUDE cycle check)
  bool ended = false;

  void read(const std::string& path, bool top) {
    const std::string canonical = std::filesystem::weakly_canonical(path).string();
    if (std::find(stack.begin(), stack.end(), canonical) != stack.end())
      throw InputError(msg(stack.back(), ": INCLUDE '", path, "' includes itself (through ", stack.size(),
                           " files); expected an INCLUDE chain without cycles"));
    if (static_cast<int>(stack.size()) >= kMaxIncludeDepth)
      throw InputError(msg(path, ": INCLUDE nested deeper than ", kMaxIncludeDepth, " files"));
    const std::string text = core::read_text_file(path, "NASTRAN bulk data");
    data.files.push_back(path);
    stack.push_back(canonical);

    std::vector<std::string> lines;
    {
      std::istringstream in(text);
      std::string l;
      while (std::getline(in, l)) {
        if (!l.empty() && l.back() == '\r') l.pop_back();
        lines.push_back(l);
      }
    }
    size_t first = 0;
    if (top)
      for (size_t i = 0; i < lines.size(); ++i)
        if (starts_with_word(upper_case(trim_blanks(lines[i])), "BEGIN")) {
          const std::string u = upper_case(trim_blanks(lines[i]));
          if (u.find("BULK") != std::string::npos) first = i + 1;
          break;
        }
    for (size_t i = first; i < lines.size() && !ended; ++i) line(path, static_cast<int>(i) + 1, lines[i]);
    stack.pop_back();
  }

  void line(const std::string& file, int ln, std::string text) {
    const std::string where = msg(file, ":", ln);
    const size_t dollar = text.find('$');
    if (dollar != std::string::npos) text.erase(dollar);
    if (trim_blanks(text).empty()) return;
    if (text.find('\t') != std::string::npos)
      throw InputError(msg(where, ": a tab character; expected spaces (a tab's field column is ambiguous)"));
    const std::string u = upper_case(trim_blanks(text));
    if (starts_with_word(u, "INCLUDE")) {
      std::string name = trim_blanks(trim_blanks(text).substr(7));
      if (name.size() >= 2 && (name.front() == '\'' || name.front() == '"') && name.back() == name.front())
        name = name.substr(1, name.size() - 2);
      if (name.empty()) throw InputError(msg(where, ": INCLUDE without a file name"));
      const std::filesystem::path p = std::filesystem::path(name).is_absolute()
                                          ? std::filesystem::path(name)
                                          : std::filesystem::path(file).parent_path() / name;
      try {
        read(p.string(), false);
      } catch (const InputError& e) {
        const std::string m = e.what();
        if (m.rfind(p.string(), 0) == 0 || m.rfind("NASTRAN bulk data " + p.string(), 0) == 0)
          throw InputError(msg(where, ": INCLUDE '", name, "': ", m));
        throw;
      }
      return;
    }
    if (starts_with_word(u, "ENDDATA")) {
      ended = true;
      return;
    }
    if (starts_with_word(u, "BEGIN")) return;  // BEGIN BULK in an included file

    std::string head;
    std::vector<std::string> fields;
    bool large = false;
    if (text.find(',') != std::string::npos) {
      const std::vector<std::string> tokens = split_commas(text);
      head = tokens.front();
      large = !head.empty() && (head.back() == '*' || head.front() == '*');
      const size_t n = large ? 4 : 8;
      fields.assign(tokens.begin() + 1, tokens.end());
      if (fields.size() > n + 1)
        throw InputError(msg(where, ": free-field line with ", fields.size(), " fields after '", head,
                             "'; expected at most ", n, " data fields and a continuation marker (continue on a "
                             "line starting with '+' or ',')"));
      if (fields.size() == n + 1) fields.pop_back();  // the continuation marker
      fields.resize(n);
    } else {
      head = trim_blanks(text.substr(0, std::min<size_t>(8, text.size())));
      const bool continuation = head.empty() || head.front() == '+' || head.front() == '*';
      large = continuation ? !head.empty() && head.front() == '*' : head.back() == '*';
      const size_t width = large ? 16 : 8, n = large ? 4 : 8;
      for (size_t k = 0; k < n; ++k) {
        const size_t col = 8 + k * width;
        fields.push_back(col < text.size() ? trim_blanks(text.substr(col, std::min(width, text.size() - col))) : "");
      }
    }
    const bool continuation = head.empty() || head.front() == '+' || head.front() == '*';
    if (continuation) {
      if (data.cards.empty() || data.cards.back().file != file || ln <= data.cards.back().line)
        throw InputError(msg(where, ": a continuation line ('", head, "') with no card before it in this file"));
      BulkCard& c = data.cards.back();
      // Each line holds 8 logical fields (large field: two lines of 4 make 8).
      c.fields.insert(c.fields.end(), fields.begin(), fields.end());
      c.field_lines.insert(c.field_lines.end(), fields.size(), ln);
      return;
    }
    BulkCard c;
    c.name = upper_case(head);
    if (!c.name.empty() && c.name.back() == '*') c.name.pop_back();
    c.fields = fields;
    c.field_lines.assign(fields.size(), ln);
    c.file = file;
    c.line = ln;
    data.cards.push_back(std::move(c));
  }
};

}  // namespace

std::string BulkCard::where() const { return msg(file, ":", line, ": ", name); }

std::string BulkCard::where_field(size_t i, const std::string& what) const {
  const int ln = i < field_lines.size() ? field_lines[i] : (field_lines.empty() ? line : field_lines.back());
  const std::string id = !fields.empty() && !fields[0].empty() ? " " + fields[0] : "";
  return msg(file, ":", ln, ": ", name, id, ", field ", 2 + i % 8 + 10 * (i / 8), " (", what, ")");
}

BulkData read_bulk_data(const std::string& path) {
  Reader r;
  r.read(path, true);
  return std::move(r.data);
}

}  // namespace fmbd::fem
