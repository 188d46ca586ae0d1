#pragma once
// The moduli of the stored states of a study's series, one results/ set per contact law
// ("moduli_hertz", "moduli_linear"), computed by the analysis of `granet moduli`.
#include <functional>
#include <string>
#include <vector>

#include "granet/core/state_results.hpp"
#include "moduli_analysis.hpp"
#include "study_description.hpp"
#include "study_series.hpp"

namespace granet::apps {

/// The numbers a study keeps of one state and law, named as in the CSV (docs/study.md): the
/// state's (info), its TI moduli, derived moduli, waves, Voigt and Reuss estimates, reduced
/// moduli; and the matrices C and C_voigt.
StateResults study_results(const Analysis& analysis);
/// The names of study_results' numbers, in the CSV's order.
const std::vector<std::string>& study_quantities();
std::string results_name(const std::string& law);

/// Computes and stores the results missing from the states of `series` (collective over
/// MPI_COMM_WORLD; rank 0 writes). `computed(index)` after each state that was computed;
/// returns how many were.
std::size_t run_series_moduli(const StudyDescription& description, const StudySeries& series, bool root,
                       const std::function<void(std::size_t index)>& computed);

}  // namespace granet::apps
