#include "study_moduli.hpp"

#include "granet/core/packing_io.hpp"
#include "mpi_session.hpp"
#include "state_checks.hpp"

namespace granet::apps {

const std::vector<std::string>& study_quantities() {
  static const std::vector<std::string> names = {
      "sigma11", "sigma22", "sigma33", "P", "phi", "z", "z_star", "x0", "K0", "c2", "f2", "kappa",
      "C11", "C22", "C12", "C23", "C44", "C55", "ti_deviation", "B", "E1", "E2", "nu12", "nu23",
      "VP1", "VP2", "VS1", "VS2", "C11_voigt", "C22_voigt", "C12_voigt", "C23_voigt", "C44_voigt", "C55_voigt",
      "B_voigt", "S_P", "S_P_reuss", "c11_reduced", "c22_reduced", "mean_normal_stiffness", "z_phi",
      // Ratios sample by sample, so that their spread is the spread of the ratio.
      "C11_over_C22", "C55_over_C44", "C11_voigt_over_C22_voigt", "C55_voigt_over_C44_voigt", "C11_voigt_over_C11",
      "C44_voigt_over_C44", "B_voigt_over_B", "S_P_reuss_over_S_P", "residual", "checks_passed"};
  return names;
}

std::string results_name(const std::string& law) { return "moduli_" + law; }

StateResults study_results(const Analysis& a) {
  const auto& s = a.state;
  const auto& t = a.ti;
  const auto& d = a.derived;
  const auto& r = a.report;
  // The Voigt estimate reduced to TI by the same averaging rule as C.
  const solvers::TransverseModuli v = solvers::transversely_isotropic(r.voigt);
  const double reduce = r.mean_contact_diameter / r.mean_normal_stiffness;  // eq. (39)
  bool passed = true;
  for (const auto& c : a.checks) passed = passed && c.passed;
  StateResults out;
  out.numbers = {{"sigma11", s.stress(0, 0)}, {"sigma22", s.stress(1, 1)}, {"sigma33", s.stress(2, 2)},
                 {"P", s.pressure}, {"phi", s.solid_fraction}, {"z", s.coordination},
                 {"z_star", s.backbone_coordination}, {"x0", s.rattler_fraction}, {"K0", s.k0}, {"c2", s.c2},
                 {"f2", s.f2}, {"kappa", s.stiffness_level}, {"C11", t.c11}, {"C22", t.c22}, {"C12", t.c12},
                 {"C23", t.c23}, {"C44", t.c44}, {"C55", t.c55}, {"ti_deviation", t.deviation}, {"B", d.bulk},
                 {"E1", d.young1}, {"E2", d.young2}, {"nu12", d.poisson12}, {"nu23", d.poisson23}, {"VP1", d.vp1},
                 {"VP2", d.vp2}, {"VS1", d.vs1}, {"VS2", d.vs2}, {"C11_voigt", v.c11}, {"C22_voigt", v.c22},
                 {"C12_voigt", v.c12}, {"C23_voigt", v.c23}, {"C44_voigt", v.c44}, {"C55_voigt", v.c55},
                 {"B_voigt", a.voigt_bulk}, {"S_P", d.proportional_compliance}, {"S_P_reuss", a.direct.reuss_compliance},
                 {"c11_reduced", t.c11 * reduce}, {"c22_reduced", t.c22 * reduce},
                 {"mean_normal_stiffness", r.mean_normal_stiffness}, {"z_phi", s.coordination * s.solid_fraction},
                 {"C11_over_C22", t.c11 / t.c22}, {"C55_over_C44", t.c55 / t.c44},
                 {"C11_voigt_over_C22_voigt", v.c11 / v.c22}, {"C55_voigt_over_C44_voigt", v.c55 / v.c44},
                 {"C11_voigt_over_C11", v.c11 / t.c11}, {"C44_voigt_over_C44", v.c44 / t.c44},
                 {"B_voigt_over_B", a.voigt_bulk / d.bulk},
                 {"S_P_reuss_over_S_P", a.direct.reuss_compliance / d.proportional_compliance},
                 {"residual", r.solve.residual},
                 {"checks_passed", passed ? 1.0 : 0.0}};
  out.texts = {{"checks", checks_field(a.checks)}, {"solver", r.solve.name}};
  out.matrices = {{"C", r.moduli}, {"C_voigt", r.voigt}};
  return out;
}

std::size_t run_series_moduli(const StudyDescription& d, const StudySeries& series, bool root,
                              const std::function<void(std::size_t)>& computed) {
  // Every rank decides what is missing before rank 0 writes anything, so that all take part in
  // the same computations. Reads and rank 0's writes are agreed steps (docs/errors.md): a rank
  // that fails alone stops every rank with its error instead of leaving them waiting.
  const auto missing = agreed([&] {
    std::vector<std::vector<std::string>> laws(count_granet_hdf5_states(series.file));
    for (std::size_t k = 0; k < laws.size(); ++k) {
      const auto stored = read_state_results(series.file, k);
      for (const std::string& law : d.laws)
        if (!stored.count(results_name(law))) laws[k].push_back(law);
    }
    return laws;
  });
  const std::size_t n = missing.size();
  std::size_t made = 0;
  for (std::size_t k = 0; k < n; ++k) {
    if (missing[k].empty()) continue;
    ++made;
    ReadOptions read_options;
    read_options.state = static_cast<long>(k);
    // Each law's analysis holds the network in parts (no matrix export): each rank reads its own.
    read_options.keep_contacts_of = stored_contacts_for(network_held(AnalysisOptions{}));
    const ReadResult read = agreed([&] { return read_packing(series.file, read_options); });
    std::map<std::string, StateResults> results;
    for (const std::string& law : missing[k]) {
      AnalysisOptions options;
      options.law = law;
      options.moduli.method = d.solver;
      const Analysis a = analyse(series.file + " state " + std::to_string(k), read, options, false, false);
      StateResults r = study_results(a);
      r.texts["law"] = law;
      results[results_name(law)] = std::move(r);
    }
    // The file is complete before any rank reads it again: the agreement waits for rank 0.
    run_agreed([&] {
      if (root) write_state_results(series.file, k, results);
    });
    if (computed) computed(k);
  }
  return made;
}

}  // namespace granet::apps
