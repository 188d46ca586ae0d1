#include "granet/network/grain_part.hpp"

#include <algorithm>
#include <climits>
#include <cstdint>
#include <limits>
#include <numeric>
#include <utility>

#include "granet/core/error.hpp"
#include "granet/core/test_failure.hpp"
#include "granet/network/dof_layout.hpp"
#include "granet/network/grain_partition.hpp"
#include "granet/network/rank_agreement.hpp"

namespace granet::network {
namespace {

/// One grain as it travels from the rank that read it to the ranks that hold it.
struct GrainRecord {
  std::uint64_t global = 0;
  std::int64_t id = 0;
  double position[3] = {0, 0, 0}, diameter = 0, velocity[3] = {0, 0, 0}, angular_velocity[3] = {0, 0, 0},
         force[3] = {0, 0, 0};
  std::int32_t shift[3] = {0, 0, 0};
  std::int32_t owner = 0;
};

int rank_of(MPI_Comm comm) {
  int r = 0;
  MPI_Comm_rank(comm, &r);
  return r;
}

int size_of(MPI_Comm comm) {
  int n = 1;
  MPI_Comm_size(comm, &n);
  return n;
}

/// An MPI count: the messages here are of grains, and a rank's grains fit in an int.
int count_of(std::size_t n) {
  GRANET_REQUIRE(n <= static_cast<std::size_t>(INT_MAX), "grain part: more than 2^31 items in one message");
  return static_cast<int>(n);
}

/// Sends items [first[r], first[r + 1]) of `send` (grouped by rank, `counts[r]` for rank r) to
/// rank r; returns what every rank sent here, in rank order, with the first item from each rank
/// in `from` (size + 1 entries). T is trivially copyable. `send` is freed before returning.
template <class T>
std::vector<T> all_to_all(MPI_Comm comm, std::vector<T> send, const std::vector<int>& send_counts,
                          std::vector<std::size_t>* from = nullptr) {
  const int size = size_of(comm);
  std::vector<int> receive_counts(size), send_offsets(size + 1, 0), receive_offsets(size + 1, 0);
  MPI_Alltoall(send_counts.data(), 1, MPI_INT, receive_counts.data(), 1, MPI_INT, comm);
  for (int r = 0; r < size; ++r) {
    send_offsets[r + 1] = count_of(static_cast<std::size_t>(send_offsets[r]) + send_counts[r]);
    receive_offsets[r + 1] = count_of(static_cast<std::size_t>(receive_offsets[r]) + receive_counts[r]);
  }
  GRANET_ASSERT(static_cast<std::size_t>(send_offsets[size]) == send.size(), "all_to_all: counts and items disagree");
  std::vector<T> receive(static_cast<std::size_t>(receive_offsets[size]));
  MPI_Datatype item;
  MPI_Type_contiguous(static_cast<int>(sizeof(T)), MPI_BYTE, &item);
  MPI_Type_commit(&item);
  MPI_Alltoallv(send.data(), send_counts.data(), send_offsets.data(), item, receive.data(), receive_counts.data(),
                receive_offsets.data(), item, comm);
  MPI_Type_free(&item);
  std::vector<T>().swap(send);
  if (from) from->assign(receive_offsets.begin(), receive_offsets.end());
  return receive;
}

/// The same with `outgoing[r]` for rank r.
template <class T>
std::vector<T> all_to_all(MPI_Comm comm, const std::vector<std::vector<T>>& outgoing, std::vector<std::size_t>* from = nullptr) {
  std::vector<int> counts;
  std::vector<T> send;
  for (const std::vector<T>& items : outgoing) {
    counts.push_back(count_of(items.size()));
    send.insert(send.end(), items.begin(), items.end());
  }
  return all_to_all(comm, std::move(send), counts, from);
}

}  // namespace

// Each (id, grain) goes to the rank id mod P, which sorts them.
void check_unique_ids(MPI_Comm comm, const Packing& rows, std::size_t first, const std::string& source) {
  struct IdOfGrain {
    std::int64_t id;
    std::uint64_t grain;
  };
  const int size = size_of(comm);
  std::vector<std::vector<IdOfGrain>> outgoing(static_cast<std::size_t>(size));
  for (std::size_t k = 0; k < rows.n_grains(); ++k)
    outgoing[static_cast<std::uint64_t>(rows.id[k]) % static_cast<std::uint64_t>(size)].push_back({rows.id[k], first + k});
  std::vector<IdOfGrain> here = all_to_all(comm, outgoing);
  std::sort(here.begin(), here.end(),
            [](const IdOfGrain& a, const IdOfGrain& b) { return a.id != b.id ? a.id < b.id : a.grain < b.grain; });
  constexpr std::uint64_t none = std::numeric_limits<std::uint64_t>::max();
  std::uint64_t later = none, earlier = 0;
  // The first of an id's grains is the earlier; the next one (by index) its first duplicate.
  for (std::size_t k = 1; k < here.size(); ++k) {
    if (here[k].id != here[k - 1].id || (k > 1 && here[k - 2].id == here[k].id)) continue;
    if (here[k].grain < later) {
      later = here[k].grain;
      earlier = here[k - 1].grain;
    }
  }
  std::uint64_t first_duplicate = none;
  MPI_Allreduce(&later, &first_duplicate, 1, MPI_UINT64_T, MPI_MIN, comm);
  agreed_step(comm, [&] {
    if (first_duplicate != none && later == first_duplicate) {
      const auto id = std::find_if(here.begin(), here.end(), [&](const IdOfGrain& g) { return g.grain == later; })->id;
      throw InputError(source + ": grain " + std::to_string(id) + ": duplicate id (also grain number " +
                       std::to_string(earlier + 1) + ")");
    }
  });
}

namespace {

/// Where the grains of a packing go: the home rank of each position of the spatial order, and
/// the ranks that hold grains of each bin, from the bins' grain counts over all ranks.
class Placement {
public:
  Placement(MPI_Comm comm, const Packing& rows, std::size_t first, std::size_t n_grains)
      : largest_(largest_of(comm, rows)), bins_(rows.cell, largest_), first_of_rank_(even_blocks(n_grains, size_of(comm))) {
    bin_.resize(rows.n_grains());
    for (std::size_t k = 0; k < rows.n_grains(); ++k) bin_[k] = bins_.bin_of(rows.cell, rows.position[k]);
    // The first position of each bin in the spatial order: its grains counted over the ranks.
    // (A count a bin, about 0.1 of them a grain in a dense packing, held while placing.)
    start_.assign(static_cast<std::size_t>(bins_.size()) + 1, 0);
    for (long long b : bin_) ++start_[static_cast<std::size_t>(b) + 1];
    MPI_Allreduce(MPI_IN_PLACE, start_.data() + 1, count_of(start_.size() - 1), MPI_UINT64_T, MPI_SUM, comm);
    std::partial_sum(start_.begin(), start_.end(), start_.begin());
    GRANET_ASSERT(start_.back() == n_grains, "grain part: the rows must cover every grain once");
    // In a bin split between ranks, grains go by index: each rank learns those bins' grains.
    std::vector<long long> split;  // (bin, grain) pairs of this rank's rows in split bins
    for (std::size_t k = 0; k < bin_.size(); ++k)
      if (is_split(bin_[k])) split.insert(split.end(), {bin_[k], static_cast<long long>(first + k)});
    int mine = count_of(split.size());
    std::vector<int> counts(static_cast<std::size_t>(size_of(comm))), offsets(counts.size() + 1, 0);
    MPI_Allgather(&mine, 1, MPI_INT, counts.data(), 1, MPI_INT, comm);
    for (std::size_t r = 0; r < counts.size(); ++r) offsets[r + 1] = count_of(static_cast<std::size_t>(offsets[r]) + counts[r]);
    std::vector<long long> all(static_cast<std::size_t>(offsets.back()));
    MPI_Allgatherv(split.data(), mine, MPI_LONG_LONG, all.data(), counts.data(), offsets.data(), MPI_LONG_LONG, comm);
    for (std::size_t k = 0; k + 1 < all.size(); k += 2) split_grains_.emplace_back(all[k], all[k + 1]);
    std::sort(split_grains_.begin(), split_grains_.end());
  }

  long long bin_of_row(std::size_t row) const { return bin_[row]; }
  double largest_diameter() const { return largest_; }

  /// The home rank of the grain `grain` in bin `bin`.
  int owner(long long bin, std::size_t grain) const {
    std::uint64_t position = start_[static_cast<std::size_t>(bin)];
    if (is_split(bin)) {
      const auto first = std::lower_bound(split_grains_.begin(), split_grains_.end(), std::make_pair(bin, 0LL));
      const auto here = std::lower_bound(first, split_grains_.end(), std::make_pair(bin, static_cast<long long>(grain)));
      position += static_cast<std::uint64_t>(here - first);
    }
    return rank_at(position);
  }

  /// The ranks (ascending) whose home grains lie in the bins adjacent to `bin` or in it, into
  /// `ranks` (reused: this runs once a grain).
  void ranks_around(long long bin, std::vector<int>& ranks) const {
    ranks.clear();
    for (long long b : bins_.neighbourhood(bin)) {
      const std::uint64_t begin = start_[static_cast<std::size_t>(b)], end = start_[static_cast<std::size_t>(b) + 1];
      if (begin == end) continue;
      for (int r = rank_at(begin); r <= rank_at(end - 1); ++r) ranks.push_back(r);
    }
    std::sort(ranks.begin(), ranks.end());
    ranks.erase(std::unique(ranks.begin(), ranks.end()), ranks.end());
  }

private:
  static double largest_of(MPI_Comm comm, const Packing& rows) {
    double largest = 0.0;
    for (double d : rows.diameter) largest = std::max(largest, d);
    MPI_Allreduce(MPI_IN_PLACE, &largest, 1, MPI_DOUBLE, MPI_MAX, comm);
    return largest > 0.0 ? largest : 1.0;
  }

  int rank_at(std::uint64_t position) const {
    return static_cast<int>(std::upper_bound(first_of_rank_.begin(), first_of_rank_.end(), position) -
                            first_of_rank_.begin()) - 1;
  }

  bool is_split(long long bin) const {
    const std::uint64_t begin = start_[static_cast<std::size_t>(bin)], end = start_[static_cast<std::size_t>(bin) + 1];
    return end > begin && rank_at(begin) != rank_at(end - 1);
  }

  double largest_;
  SpatialBins bins_;
  std::vector<std::size_t> first_of_rank_;
  std::vector<long long> bin_;
  std::vector<std::uint64_t> start_;
  std::vector<std::pair<long long, long long>> split_grains_;
};

GrainRecord record_of(const Packing& rows, const std::vector<Eigen::Vector3i>& shifts, std::size_t k,
                      std::size_t global, int owner) {
  GrainRecord g;
  g.global = global;
  g.id = rows.id[k];
  for (int d = 0; d < 3; ++d) {
    g.position[d] = rows.position[k][d];
    g.velocity[d] = rows.velocity[k][d];
    g.angular_velocity[d] = rows.angular_velocity[k][d];
    g.force[d] = rows.reported_force.empty() ? 0.0 : rows.reported_force[k][d];
    g.shift[d] = shifts.empty() ? 0 : shifts[k][d];
  }
  g.diameter = rows.diameter[k];
  g.owner = owner;
  return g;
}

/// Who sends each held halo grain and to whom the home grains go: each rank asks the owners of
/// its halo grains for them, in ascending index.
void plan_halo_exchange(MPI_Comm comm, GrainPart& part) {
  const int size = size_of(comm);
  // What each rank receives from each owner: its halo grains of that owner, ascending.
  std::vector<std::vector<std::size_t>> receive(static_cast<std::size_t>(size));
  for (std::size_t k = 0; k < part.n_held(); ++k)
    if (!part.home[k]) receive[static_cast<std::size_t>(part.owner[k])].push_back(k);
  std::vector<std::vector<std::uint64_t>> requests(static_cast<std::size_t>(size));
  for (int r = 0; r < size; ++r)
    for (std::size_t k : receive[static_cast<std::size_t>(r)]) requests[static_cast<std::size_t>(r)].push_back(part.global[k]);
  std::vector<std::size_t> from;
  const std::vector<std::uint64_t> asked = all_to_all(comm, requests, &from);
  for (int r = 0; r < size; ++r) {
    GrainPart::Neighbour neighbour;
    neighbour.rank = r;
    for (std::size_t q = from[static_cast<std::size_t>(r)]; q < from[static_cast<std::size_t>(r) + 1]; ++q) {
      const std::size_t local = part.local_of(asked[q]);
      GRANET_ASSERT(local < part.n_held() && part.home[local], "grain part: a halo grain asked of a rank not its owner");
      neighbour.send.push_back(local);
    }
    neighbour.receive = std::move(receive[static_cast<std::size_t>(r)]);
    // A rank asks nothing of itself: its own grains are all home.
    if (!neighbour.send.empty() || !neighbour.receive.empty()) part.neighbours.push_back(std::move(neighbour));
  }
}

template <class T>
void exchange(MPI_Comm comm, const GrainPart& part, std::vector<T>& values) {
  GRANET_ASSERT(values.size() == part.n_held(), "exchange_halo: one value per held grain");
  const int size = size_of(comm);
  std::vector<std::vector<T>> outgoing(static_cast<std::size_t>(size));
  for (const GrainPart::Neighbour& n : part.neighbours)
    for (std::size_t k : n.send) outgoing[static_cast<std::size_t>(n.rank)].push_back(values[k]);
  std::vector<std::size_t> from;
  const std::vector<T> incoming = all_to_all(comm, outgoing, &from);
  for (const GrainPart::Neighbour& n : part.neighbours) {
    const std::size_t at = from[static_cast<std::size_t>(n.rank)];
    GRANET_ASSERT(from[static_cast<std::size_t>(n.rank) + 1] - at == n.receive.size(), "exchange_halo: plans disagree");
    for (std::size_t q = 0; q < n.receive.size(); ++q) values[n.receive[q]] = incoming[at + q];
  }
}

}  // namespace

std::size_t GrainPart::local_of(std::size_t global_index) const {
  const auto at = std::lower_bound(global.begin(), global.end(), global_index);
  return at != global.end() && *at == global_index ? static_cast<std::size_t>(at - global.begin()) : n_held();
}

GrainPart distribute_grains(MPI_Comm comm, Packing rows, const std::vector<Eigen::Vector3i>& shifts,
                            std::size_t first, std::size_t n_grains) {
  const int rank = rank_of(comm), size = size_of(comm);
  const Placement placement(comm, rows, first, n_grains);
  // Each grain to its home rank and the ranks whose halo it is in (the home rank is among the
  // ranks of its own bin): counted, then written in place, so that the records are made once.
  std::vector<int> counts(static_cast<std::size_t>(size), 0), ranks;
  for (std::size_t k = 0; k < rows.n_grains(); ++k) {
    placement.ranks_around(placement.bin_of_row(k), ranks);
    for (int r : ranks) ++counts[static_cast<std::size_t>(r)];
  }
  std::vector<std::size_t> cursor(static_cast<std::size_t>(size), 0);
  for (int r = 1; r < size; ++r) cursor[r] = cursor[r - 1] + static_cast<std::size_t>(counts[r - 1]);
  std::vector<GrainRecord> send(cursor.back() + static_cast<std::size_t>(counts.back()));
  for (std::size_t k = 0; k < rows.n_grains(); ++k) {
    const long long bin = placement.bin_of_row(k);
    const GrainRecord g = record_of(rows, shifts, k, first + k, placement.owner(bin, first + k));
    placement.ranks_around(bin, ranks);
    for (int r : ranks) send[cursor[static_cast<std::size_t>(r)]++] = g;
  }
  int forces = rows.reported_force.empty() ? 0 : 1;
  MPI_Allreduce(MPI_IN_PLACE, &forces, 1, MPI_INT, MPI_MAX, comm);
  Packing frame;  // the rows' cell and material, without their grains
  frame.cell = rows.cell;
  frame.material = rows.material;
  frame.has_contacts = rows.has_contacts;
  rows = Packing();
  std::vector<GrainRecord> held = all_to_all(comm, std::move(send), counts);
  std::sort(held.begin(), held.end(), [](const GrainRecord& a, const GrainRecord& b) { return a.global < b.global; });

  GrainPart part;
  part.n_grains = n_grains;
  part.largest_diameter = placement.largest_diameter();
  part.packing = std::move(frame);
  const std::size_t n = held.size();
  part.packing.id.resize(n);
  part.packing.position.resize(n);
  part.packing.diameter.resize(n);
  part.packing.velocity.resize(n);
  part.packing.angular_velocity.resize(n);
  if (forces) part.packing.reported_force.resize(n);
  part.global.resize(n);
  part.home.resize(n);
  part.owner.resize(n);
  part.shift.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const GrainRecord& g = held[k];
    part.global[k] = static_cast<std::size_t>(g.global);
    part.owner[k] = g.owner;
    part.home[k] = g.owner == rank;
    part.packing.id[k] = g.id;
    part.packing.position[k] = Eigen::Vector3d(g.position[0], g.position[1], g.position[2]);
    part.packing.diameter[k] = g.diameter;
    part.packing.velocity[k] = Eigen::Vector3d(g.velocity[0], g.velocity[1], g.velocity[2]);
    part.packing.angular_velocity[k] = Eigen::Vector3d(g.angular_velocity[0], g.angular_velocity[1], g.angular_velocity[2]);
    if (forces) part.packing.reported_force[k] = Eigen::Vector3d(g.force[0], g.force[1], g.force[2]);
    part.shift[k] = Eigen::Vector3i(g.shift[0], g.shift[1], g.shift[2]);
  }
  std::vector<GrainRecord>().swap(held);
  // Stored contacts are read for the part's grains afterwards; until then it keeps them for none.
  if (part.packing.has_contacts) part.packing.contacts_kept_for.assign(n, false);
  plan_halo_exchange(comm, part);
  return part;
}

GrainPart read_grain_part(MPI_Comm comm, const std::string& path, long state, const MaterialOverride& material,
                          std::size_t* wrapped) {
  const int rank = rank_of(comm), size = size_of(comm);
  std::size_t n = 0;
  agreed_step(comm, [&] { n = count_granet_hdf5_grains(path, state); });
  const std::vector<std::size_t> first = even_blocks(n, size);
  const std::size_t begin = first[static_cast<std::size_t>(rank)], end = first[static_cast<std::size_t>(rank) + 1];
  Packing rows;
  agreed_step(comm, [&] {
    inject_test_failure("read");
    rows = read_granet_hdf5_grain_rows(path, state, begin, end - begin).packing;
  });
  // Ids first, over the whole packing, so that a duplicate is named as the whole read names it.
  check_unique_ids(comm, rows, begin, path);
  std::vector<Eigen::Vector3i> shifts;
  unsigned long long moved = 0;
  agreed_step(comm, [&] {
    material.apply(rows.material);
    if (rows.n_grains() > 0) {
      rows.validate(path, begin);
    } else {
      // More ranks than grains: this rank reads none, and checks what it has.
      try {
        rows.material.validate();
      } catch (const InputError& e) {
        throw InputError(path + ": material: " + e.what());
      }
    }
    moved = rows.wrap_into_cell(&shifts);
  });
  MPI_Allreduce(MPI_IN_PLACE, &moved, 1, MPI_UNSIGNED_LONG_LONG, MPI_SUM, comm);
  if (wrapped) *wrapped = static_cast<std::size_t>(moved);
  return distribute_grains(comm, std::move(rows), shifts, begin, n);
}

void read_stored_contacts_of_part(MPI_Comm comm, const std::string& path, long state, GrainPart& part) {
  agreed_step(comm, [&] {
    part.n_far_stored_contacts =
        read_granet_hdf5_contacts(path, state, part.packing, part.home, HeldGrains{part.n_grains, &part.global});
    shift_images(part.packing.contacts, part.shift);
  });
}

void exchange_halo(MPI_Comm comm, const GrainPart& part, std::vector<long long>& values) { exchange(comm, part, values); }

void exchange_halo(MPI_Comm comm, const GrainPart& part, std::vector<unsigned char>& values) {
  exchange(comm, part, values);
}

}  // namespace granet::network
