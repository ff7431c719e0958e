// Format choice and dispatch of imported decks (see fem/fe_deck.hpp).
#include "fem/fe_deck.hpp"

#include <filesystem>

#include "core/errors.hpp"
#include "fem/bulk_data_cards.hpp"

namespace fmbd::fem {

MeshFormat mesh_format(const std::string& path, const std::string& format) {
  if (format == "gmsh") return MeshFormat::Gmsh;
  if (format == "nastran") return MeshFormat::Nastran;
  if (format == "abaqus") return MeshFormat::Abaqus;
  if (!format.empty())
    throw InputError(msg("mesh format '", format, "' is not known (expected gmsh, nastran or abaqus)"));
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".bdf" || ext == ".dat" || ext == ".nas" || ext == ".blk" || ext == ".bulk") return MeshFormat::Nastran;
  if (ext == ".inp") return MeshFormat::Abaqus;
  return MeshFormat::Gmsh;
}

Model read_fe_deck(const std::string& path, MeshFormat format) {
  FMBD_CHECK(format != MeshFormat::Gmsh);
  return format == MeshFormat::Nastran ? read_nastran_deck(path) : read_abaqus_deck(path);
}

std::vector<std::string> fe_deck_files(const std::string& path, MeshFormat format) {
  if (format == MeshFormat::Nastran) return read_bulk_data(path).files;
  return {path};
}

}  // namespace fmbd::fem
