// Format detection, dispatch and the checks every reader shares.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "granet/core/error.hpp"
#include "granet/core/packing_io.hpp"
#include "granet/core/test_failure.hpp"

namespace granet {

PackingFormat parse_format_name(const std::string& name) {
  if (name == "auto") return PackingFormat::automatic;
  if (name == "granet" || name == "hdf5") return PackingFormat::granet_hdf5;
  if (name == "lammps") return PackingFormat::lammps_dump;
  if (name == "text") return PackingFormat::plain_text;
  throw InputError("unknown packing format '" + name + "' (expected auto, granet, lammps or text)");
}

std::string format_name(PackingFormat format) {
  switch (format) {
    case PackingFormat::automatic: return "auto";
    case PackingFormat::granet_hdf5: return "granet";
    case PackingFormat::lammps_dump: return "lammps";
    case PackingFormat::plain_text: return "text";
  }
  return "unknown";
}

void MaterialOverride::apply(Material& material) const {
  if (youngs_modulus) material.youngs_modulus = *youngs_modulus;
  if (poisson_ratio) material.poisson_ratio = *poisson_ratio;
  if (friction) material.friction = *friction;
  if (density) material.density = *density;
}

PackingFormat detect_format(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  GRANET_REQUIRE(in, path + ": cannot open file for reading");
  char head[512] = {};
  in.read(head, sizeof head);
  const std::string start(head, static_cast<std::size_t>(in.gcount()));
  GRANET_REQUIRE(!start.empty(), path + ": empty file");
  if (start.compare(0, 8, "\x89HDF\r\n\x1a\n") == 0) return PackingFormat::granet_hdf5;
  // A LAMMPS dump starts with an ITEM: header (TIMESTEP, or UNITS/TIME before it).
  const std::size_t first = start.find_first_not_of(" \t\r\n");
  if (first != std::string::npos && start.compare(first, 5, "ITEM:") == 0) return PackingFormat::lammps_dump;
  return PackingFormat::plain_text;
}

ReadResult read_packing(const std::string& path, const ReadOptions& options) {
  inject_test_failure("read");
  GRANET_REQUIRE(std::filesystem::exists(path), path + ": no such file");
  GRANET_REQUIRE(!std::filesystem::is_directory(path), path + ": is a directory, not a packing file");
  ReadResult result;
  result.format = options.format == PackingFormat::automatic ? detect_format(path) : options.format;
  switch (result.format) {
    case PackingFormat::granet_hdf5: {
      const StoredContactsRead contacts =
          options.keep_contacts_of ? StoredContactsRead::later : StoredContactsRead::with_grains;
      PackingState state = read_granet_hdf5_state(path, options.state, contacts);
      result.packing = std::move(state.packing);
      result.label = std::move(state.label);
      const auto record = state.run_texts.find("equilibrium");
      if (record != state.run_texts.end()) result.equilibrium = record->second;
      result.run_numbers = std::move(state.run_numbers);
      break;
    }
    case PackingFormat::lammps_dump: result.packing = read_lammps_dump(path, options.frame); break;
    case PackingFormat::plain_text: result.packing = read_plain_text(path); break;
    case PackingFormat::automatic: break;
  }
  options.material.apply(result.packing.material);
  result.packing.validate(path);
  std::vector<Eigen::Vector3i> shifts;
  const std::size_t moved = result.packing.wrap_into_cell(&shifts);
  if (options.keep_contacts_of && result.format == PackingFormat::granet_hdf5) {
    // The contacts to keep depend on the grains where the network will see them: in the cell.
    const std::vector<bool> keep = options.keep_contacts_of(result.packing);
    GRANET_ASSERT(keep.size() == result.packing.n_grains(), "keep_contacts_of: one flag per grain");
    read_granet_hdf5_contacts(path, options.state, result.packing, keep);
    shift_images(result.packing.contacts, shifts);
  }
  if (moved > 0) {
    result.notes.push_back(std::to_string(moved) + " grain(s) outside the cell were wrapped into it");
  }
  return result;
}

void write_atomically(const std::string& path, const std::function<void(const std::string&)>& write) {
  const std::filesystem::path target(path);
  std::filesystem::path temporary = target;
  temporary += ".tmp." + std::to_string(static_cast<long>(::getpid()));
  try {
    write(temporary.string());
    inject_test_failure("rename");
    std::filesystem::rename(temporary, target);
  } catch (const std::filesystem::filesystem_error& e) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw IoError(path + ": cannot write: " + e.code().message());
  } catch (const IoError& e) {
    // The writer names the temporary file; the user knows the path they asked for.
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw IoError(path + ": cannot write (" + e.what() + ")");
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw;
  }
}

}  // namespace granet
