#pragma once
// Reading and writing packings: granet HDF5, LAMMPS/LIGGGHTS `dump custom`, plain text.
// Formats are described in docs/formats.md and docs/hdf5_schema.md.
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "granet/core/packing.hpp"

namespace granet {

enum class PackingFormat { automatic, granet_hdf5, lammps_dump, plain_text };

/// "auto", "granet", "lammps", "text"; throws InputError for anything else.
PackingFormat parse_format_name(const std::string& name);
std::string format_name(PackingFormat format);

/// Material properties given on a command line; each one set replaces the file's value.
struct MaterialOverride {
  std::optional<double> youngs_modulus, poisson_ratio, friction, density;
  void apply(Material& material) const;
};

struct ReadOptions {
  PackingFormat format = PackingFormat::automatic;
  /// LAMMPS frame, 0-based; negative counts from the end (-1: the last one).
  long frame = -1;
  /// State of a granet HDF5 series, 0-based; negative counts from the end.
  long state = -1;
  MaterialOverride material;
  /// When set, the packing keeps only the stored contacts that touch a grain this function
  /// flags (one flag per grain), given the grains as read: validated, wrapped into the cell and
  /// with `material` applied. Every stored contact is still checked, but read in blocks and
  /// dropped when not kept, so that no reader holds them all; the packing records the flags
  /// (Packing::contacts_kept_for). For MPI ranks that each hold a part of a large network
  /// (network_part.hpp's stored_contacts_of_part). Formats other than granet HDF5 store none.
  std::function<std::vector<bool>(const Packing&)> keep_contacts_of;
};

struct ReadResult {
  Packing packing;
  PackingFormat format = PackingFormat::automatic;
  std::vector<std::string> notes;  ///< things the reader changed, e.g. grains wrapped
  std::string label;               ///< the state's label (granet HDF5); empty for other formats
  /// The state's stored equilibrium record (granet HDF5 run/equilibrium: "met" or "not met");
  /// empty when the file has none.
  std::string equilibrium;
  /// The state's run/ numbers (granet HDF5): criteria, engine parameters; empty otherwise.
  std::map<std::string, double> run_numbers;
};

/// Looks at the first bytes: the HDF5 signature, a LAMMPS "ITEM:" header, else plain text.
PackingFormat detect_format(const std::string& path);

/// Reads one packing, validates it (Packing::validate) and wraps grains into the cell.
/// Throws InputError naming file, line (or HDF5 object) and field on bad input.
ReadResult read_packing(const std::string& path, const ReadOptions& options = {});

// ---- Individual formats --------------------------------------------------------------------

/// Plain text: first line "L1 L2 L3", then one "id x y z diameter" line per grain.
Packing read_plain_text(const std::string& path);
void write_plain_text(const std::string& path, const Packing& packing);

/// LAMMPS `dump custom`: frame `frame` (negative from the end).
Packing read_lammps_dump(const std::string& path, long frame = -1);
/// Writes one frame with columns id type x y z radius vx vy vz omegax omegay omegaz.
void write_lammps_dump(const std::string& path, const Packing& packing, std::int64_t timestep = 0);

/// All states of a granet HDF5 file, in order.
std::vector<PackingState> read_granet_hdf5(const std::string& path);
/// Whether read_granet_hdf5_state reads the stored contacts, or leaves them for
/// read_granet_hdf5_contacts.
enum class StoredContactsRead { with_grains, later };
/// One state (0-based; negative counts from the end) without reading the others.
PackingState read_granet_hdf5_state(const std::string& path, long index = -1,
                                    StoredContactsRead contacts = StoredContactsRead::with_grains);
/// The stored contacts of state `index` that touch a grain flagged in `keep` (one flag per
/// grain), read into `packing` (that state's grains, as read with StoredContactsRead::later:
/// images as stored, not shifted by a wrap), which records `keep` as its contacts_kept_for
/// (when the state stores contacts).
/// Every stored contact is checked; they are read in blocks and only the kept ones held.
void read_granet_hdf5_contacts(const std::string& path, long index, Packing& packing, const std::vector<bool>& keep);
/// Some grains of a packing, as a reader that holds only those sees them (the MPI ranks of
/// network/grain_part.hpp): their indices in the whole packing.
struct HeldGrains {
  std::size_t n_grains = 0;                          ///< of the whole packing
  const std::vector<std::size_t>* global = nullptr;  ///< each held grain's index, ascending
};
/// The same for a reader that holds the grains `held` (in `packing`, in that order): the stored
/// contacts that touch a grain flagged in `keep` (one flag per held grain) and whose two grains
/// are held, in the held grains' indices, images as stored. Returns how many stored contacts
/// were left out because a flagged grain, the lower of the two, is joined to a grain not held.
/// Every stored contact is checked against the whole packing's grains.
std::size_t read_granet_hdf5_contacts(const std::string& path, long index, Packing& packing,
                                      const std::vector<bool>& keep, const HeldGrains& held);
/// Number of grains of state `index` (negative from the end) without reading them.
std::size_t count_granet_hdf5_grains(const std::string& path, long index = -1);
/// Grains [first, first + count) of state `index` (0-based, negative from the end), read as
/// HDF5 hyperslabs, so that each of several readers reads its own rows of a large packing (the
/// MPI ranks of network/grain_part.hpp): the state with only those grains, as stored (neither
/// validated nor wrapped), and none of its stored contacts. When it stores contacts, the packing
/// has_contacts and keeps them for none of its grains (contacts_kept_for all false). The rows
/// must lie inside [0, count_granet_hdf5_grains).
PackingState read_granet_hdf5_grain_rows(const std::string& path, long index, std::size_t first, std::size_t count);
/// Number of states without reading them.
std::size_t count_granet_hdf5_states(const std::string& path);
void write_granet_hdf5(const std::string& path, const std::vector<PackingState>& states);
void write_granet_hdf5(const std::string& path, const Packing& packing);

/// Schema version this build reads and writes.
constexpr int granet_hdf5_schema_version = 1;

/// Writes a file atomically: `write` fills a temporary file beside `path`, which is then
/// renamed onto `path`. On any exception the temporary file is removed and `path` untouched.
/// A failed write or rename (a full disk, a read-only directory) is an IoError naming `path`.
void write_atomically(const std::string& path, const std::function<void(const std::string&)>& write);

}  // namespace granet
