#pragma once
// The DEM of one series of a study: a sample prepared at the first level (granet prepare's
// dynamics::prepare), then the oedometric path one level at a time (granet compress's
// dynamics::oedometric_path), each state appended to the series' granet HDF5 file as it is made.
#include <functional>
#include <mutex>
#include <string>

#include "study_description.hpp"

namespace granet::apps {

/// One sample of one state: its file, `<out>/<state>_s<sample>.h5`, and its seed.
struct StudySeries {
  std::string state;
  std::size_t sample = 0;  ///< 0-based
  std::uint64_t seed = 1;
  std::string file;
  std::string name() const;  ///< e.g. "DHi s1"
};

/// Every series of a study, state by state.
std::vector<StudySeries> study_series(const StudyDescription& description, const std::string& out_directory);

/// How far a series is: stored states (0 when its file does not exist yet).
std::size_t stored_states(const StudySeries& series);

struct SeriesProgress {
  /// What the DEM is doing now (a progress line), from the running thread.
  std::function<void(const std::string& text)> running;
  /// A state has been stored: its path index, and the seconds it took (preparation or level).
  std::function<void(std::size_t index, double seconds)> stored;
};

/// Makes the states of `series` that its file does not hold yet. A rerun continues from the
/// last stored state as read from the file, which is also where an uninterrupted run starts
/// each level from, so both make the same states. `hdf5` serialises the HDF5 library, which
/// is not thread-safe. Throws InputError if the stored states are of another description.
void run_series_dem(const StudyDescription& description, const StudySeries& series, std::mutex& hdf5,
                    const SeriesProgress& progress);

}  // namespace granet::apps
