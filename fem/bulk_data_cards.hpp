#pragma once
// NASTRAN bulk data as cards: the tokenizer under fem/nastran_reader.hpp.
//
// Formats, per physical line (80 columns, the tenth field a continuation
// marker that is read past):
//  - small field: ten 8-column fields; field 1 the card name, 2-9 data;
//  - large field: the name ends with '*' (GRID*); field 1 is 8 columns, then
//    four 16-column data fields (columns 9-72), then the marker;
//  - free field: any line holding a comma; fields separated by commas, at most
//    8 data fields after the name (a ninth is the continuation marker); a name
//    ending with '*' holds 4 data fields per line, as large field does.
// A continuation line starts with '+' or '*' ('*': large field) or has a blank
// first field (8 spaces, or an empty first free field); its data fields follow
// the previous line's, each line padded to its 8 (or 4) fields, so field
// positions are the printed ones. Continuations are taken in order; their
// markers are not matched. '$' starts a comment; blank lines are ignored.
// Tabs are refused (their column is ambiguous).
//
// `INCLUDE 'file'` (quoted or not, on one line) reads the file in place,
// resolved against the including file's folder; cycles are refused. When the
// top file has a `BEGIN BULK` line, the lines before it (executive and case
// control) are not read; `ENDDATA` ends the input.
#include <string>
#include <vector>

namespace fmbd::fem {

struct BulkCard {
  std::string name;                 ///< upper case, without the large-field '*'
  std::vector<std::string> fields;  ///< data fields (field 2 of the first line is fields[0]), trimmed
  std::vector<int> field_lines;     ///< physical line of each field
  std::string file;                 ///< where the card starts
  int line = 0;

  /// "FILE:LINE: NAME" of the card's first line, for messages.
  std::string where() const;
  /// "FILE:LINE: NAME ID, field N (WHAT)": the line of data field `i`, its
  /// printed field number (2-9 on the first line, 12-19 on the next, ...).
  std::string where_field(size_t i, const std::string& what) const;
};

struct BulkData {
  std::vector<BulkCard> cards;
  std::vector<std::string> files;  ///< the top file first, then every INCLUDE read
};

/// Reads `path` and its INCLUDEs. Throws InputError naming the file and line
/// for a file that cannot be read, a tab, a continuation with no card before
/// it, a free-field line with more than 9 fields after the name, an INCLUDE
/// cycle or a missing INCLUDE file.
BulkData read_bulk_data(const std::string& path);

}  // namespace fmbd::fem
