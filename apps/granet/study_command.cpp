#include "study_command.hpp"

#include <mpi.h>

#include <atomic>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <thread>

#include "granet/core/error.hpp"
#include "granet/core/packing_io.hpp"
#include "mpi_session.hpp"
#include "option_checks.hpp"
#include "progress_line.hpp"
#include "study_description.hpp"
#include "study_moduli.hpp"
#include "study_progress.hpp"
#include "study_series.hpp"
#include "study_table.hpp"
#include "writable_outputs.hpp"

namespace granet::apps {
namespace {

/// Options given on the command line; each one set replaces the description's value.
struct StudyCommandOptions {
  std::string out;
  std::string config;
  std::optional<std::vector<std::string>> states, laws;
  std::optional<std::size_t> samples, n;
  std::optional<std::uint64_t> first_seed;
  std::optional<std::vector<double>> sigma1;
  bool no_unload = false;
  std::optional<double> preparation_inertia, path_inertia;
  std::optional<std::int64_t> stabilization_steps;
  std::optional<std::string> solver;
  bool fixed_shear = false;
  bool axial_dilation = false;
  bool damped_dynamics = false;
  std::optional<double> time_step_fraction;
  std::size_t jobs = 0;
  bool no_plots = false;
  std::string python = GRANET_PYTHON;
  std::string plot_script = GRANET_PLOT_STUDY;
  bool quiet = false;
};

nlohmann::json read_json_file(const std::string& path) {
  std::ifstream in(path);
  GRANET_REQUIRE(in, path + ": cannot open");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path + ": not JSON: " + e.what());
  }
}

/// The description: the one stored in DIR/study.json by a former run (so that `granet study
/// --out DIR` resumes it), else the seed's defaults; then --config; then the options. A rerun
/// must describe the same study as the stored one.
StudyDescription describe_study(const StudyCommandOptions& o) {
  const std::string stored_path = (std::filesystem::path(o.out) / "study.json").string();
  const bool stored = std::filesystem::exists(stored_path);
  // A study.json without fixed_shear was written before shear-stress control: its states were
  // made with the shear strains held, and its rerun continues it so; one without
  // axial_dilation, before DLo was dilated along every axis; one without damped_dynamics, before
  // the frictionless stages were minimised by FIRE; one without time_step_fraction, before the
  // time step was 0.2.
  auto read_stored = [&](StudyDescription& into) {
    const nlohmann::json j = read_json_file(stored_path);
    read_study_description(j, stored_path, into);
    if (j.is_object() && !j.contains("fixed_shear")) into.fixed_shear = true;
    if (j.is_object() && !j.contains("axial_dilation")) into.axial_dilation = true;
    if (j.is_object() && !j.contains("damped_dynamics")) into.damped_dynamics = true;
    if (j.is_object() && !j.contains("time_step_fraction")) into.time_step_fraction = 0.1;
  };
  StudyDescription d;
  if (stored) read_stored(d);
  if (!o.config.empty()) read_study_description(read_json_file(o.config), o.config, d);
  if (o.states) d.states = *o.states;
  if (o.laws) d.laws = *o.laws;
  if (o.samples) d.samples = *o.samples;
  if (o.n) d.n = *o.n;
  if (o.first_seed) d.first_seed = *o.first_seed;
  if (o.sigma1) d.sigma1 = *o.sigma1;
  if (o.no_unload) d.unload = false;
  if (o.preparation_inertia) d.preparation_inertia = *o.preparation_inertia;
  if (o.path_inertia) d.path_inertia = *o.path_inertia;
  if (o.stabilization_steps) d.stabilization_steps = *o.stabilization_steps;
  if (o.solver) d.solver = *o.solver;
  if (o.fixed_shear) d.fixed_shear = true;
  if (o.axial_dilation) d.axial_dilation = true;
  if (o.damped_dynamics) d.damped_dynamics = true;
  if (o.time_step_fraction) d.time_step_fraction = *o.time_step_fraction;
  d.validate();
  if (stored) {
    StudyDescription before;
    read_stored(before);
    GRANET_REQUIRE(to_json(before) == to_json(d), stored_path + " describes another study than the one asked for (" +
                                                      to_json(before).dump() + "); use another --out to make a new one");
  }
  return d;
}

/// What a run found on disk and what it made: the proof that a rerun recomputes nothing.
struct StudyCounts {
  std::size_t states_found = 0, states_made = 0;
  std::size_t results_found = 0, results_made = 0;  ///< states with all (found) or some missing (made) results
};

/// The DEM of every series, `jobs` side by side (rank 0 only).
void run_dem_phase(const StudyDescription& d, const std::vector<StudySeries>& all, std::size_t jobs, bool quiet,
                   StudyCounts& counts) {
  const std::size_t per_series = study_path(d).size();
  StudyProgress progress(jobs, all.size(), per_series);
  std::vector<const StudySeries*> todo;
  for (const StudySeries& s : all) {
    const std::size_t stored = stored_states(s);
    counts.states_found += stored;
    progress.already_stored(stored > 0 ? 1 : 0, stored > 0 ? stored - 1 : 0);
    if (stored < per_series) todo.push_back(&s);
  }
  if (todo.empty()) return;
  std::atomic<std::size_t> made{0};
  std::mutex hdf5, done_mutex;
  std::condition_variable done;
  std::atomic<std::size_t> next{0};
  std::size_t running = std::min(jobs, todo.size());
  std::exception_ptr failure;
  std::vector<std::thread> workers;
  for (std::size_t w = 0; w < running; ++w) {
    workers.emplace_back([&, w] {
      try {
        for (std::size_t k; !failure && (k = next++) < todo.size();) {
          SeriesProgress report;
          report.running = [&](const std::string& text) { progress.running(w, text); };
          report.stored = [&](std::size_t index, double seconds) {
            progress.stored(index, seconds);
            ++made;
          };
          run_series_dem(d, *todo[k], hdf5, report);
          progress.running(w, "");
        }
      } catch (...) {
        std::lock_guard<std::mutex> lock(done_mutex);
        if (!failure) failure = std::current_exception();
      }
      std::lock_guard<std::mutex> lock(done_mutex);
      --running;
      done.notify_all();
    });
  }
  {
    ProgressLine line(!quiet, 30.0);
    std::unique_lock<std::mutex> lock(done_mutex);
    while (running > 0) {
      done.wait_for(lock, std::chrono::seconds(1));
      line.update(progress.line());
    }
  }
  for (auto& t : workers) t.join();
  counts.states_made = made;
  if (failure) std::rethrow_exception(failure);
}

/// The figures, when Python and matplotlib are there (tools/plot_study.py can be run later).
void make_figures(const StudyCommandOptions& o, const std::string& csv) {
  const std::string figures = (std::filesystem::path(o.out) / "figures").string();
  const std::string rerun = o.python + " " + o.plot_script + " " + csv + " " + figures;
  if (!std::filesystem::exists(o.plot_script) ||
      std::system((o.python + " -c 'import matplotlib' > /dev/null 2>&1").c_str()) != 0) {
    std::printf("figures: skipped (needs %s with matplotlib, Debian python3-matplotlib, and %s); later: %s\n",
                o.python.c_str(), o.plot_script.c_str(), rerun.c_str());
    return;
  }
  std::fflush(stdout);  // before the script's own output
  if (std::system((rerun + (o.quiet ? " > /dev/null" : "")).c_str()) != 0) {
    std::printf("figures: %s failed (the table is complete)\n", rerun.c_str());
    return;
  }
  std::printf("figures: %s (e.g. %s/fig01_C11_C22.png)\n", figures.c_str(), figures.c_str());
}

void run_study(const StudyCommandOptions& o, const MpiSession& mpi) {
  // The steps where ranks may fail alone are agreed (docs/errors.md): a failure in rank 0's DEM
  // phase reaches the other ranks instead of leaving them in the next collective. Each agreed
  // step also ends together on every rank, as a barrier would.
  const std::string stored_path = (std::filesystem::path(o.out) / "study.json").string();
  const StudyDescription d = agreed([&] {
    std::error_code error;
    std::filesystem::create_directories(o.out, error);
    GRANET_CHECK_IO(!error, o.out + ": cannot create the study's directory (" + error.message() + ")");
    return describe_study(o);  // every rank has read study.json before rank 0 writes it
  });
  const std::vector<StudySeries> all = study_series(d, o.out);
  StudyCounts counts;
  const std::size_t jobs =
      o.jobs > 0 ? o.jobs : std::max<std::size_t>(1, std::min<std::size_t>(std::thread::hardware_concurrency(), all.size()));
  run_agreed([&] {
    if (!mpi.is_root()) return;
    require_writable_outputs({{"--out", stored_path}});
    write_atomically(stored_path, [&](const std::string& temporary) { std::ofstream(temporary) << to_json(d).dump(2) << '\n'; });
    if (!o.quiet)
      std::fprintf(stderr, "study: %zu series (%zu states x %zu samples), N = %zu, %zu states each, %zu job(s), in %s\n",
                   all.size(), d.states.size(), d.samples, d.n, study_path(d).size(), jobs, o.out.c_str());
    run_dem_phase(d, all, jobs, o.quiet, counts);  // the DEM is serial: rank 0's threads
  });
  {
    // The moduli: every rank (the solvers are parallel), series after series.
    ProgressLine line(mpi.is_root() && !o.quiet, 30.0);
    const std::size_t total = all.size() * study_path(d).size();
    std::size_t seen = 0, computed = 0;  // states of the series before this one; states computed
    for (const StudySeries& s : all) {
      const std::size_t made = run_series_moduli(d, s, mpi.is_root(), [&](std::size_t index) {
        const double per_state = line.elapsed() / static_cast<double>(++computed);
        const std::size_t left = total - seen - index - 1;
        line.update("study: moduli of " + s.name() + " state " + std::to_string(index + 1) + "/" +
                    std::to_string(study_path(d).size()) + ", " + duration_text(line.elapsed()) +
                    " elapsed, at most " + duration_text(per_state * static_cast<double>(left)) + " left");
      });
      seen += study_path(d).size();
      counts.results_made += made;
      counts.results_found += study_path(d).size() - made;
    }
  }
  if (!mpi.is_root()) return;
  const std::vector<StudyRow> rows = study_table(d, all);
  const std::string csv = (std::filesystem::path(o.out) / "study.csv").string();
  write_study_csv(csv, rows);
  write_study_samples_csv((std::filesystem::path(o.out) / "samples.csv").string(), rows);
  print_study_summary(rows);
  std::printf("states: %zu found stored, %zu made; moduli: %zu states found with their results, %zu computed\n",
              counts.states_found, counts.states_made, counts.results_found, counts.results_made);
  std::printf("table: %s\n", csv.c_str());
  if (!o.no_plots) make_figures(o, csv);
}

}  // namespace

void register_study_command(CLI::App& app, const MpiSession& mpi) {
  auto o = std::make_shared<StudyCommandOptions>();
  CLI::App* c = app.add_subcommand("study", "The seed's study: states along the oedometric cycle, their moduli, table and figures");
  c->add_option("--out", o->out, "Directory of the study (its HDF5 series, study.json, study.csv, figures/); rerun to resume")
      ->required();
  c->add_option("--config", o->config, "JSON description of the study (docs/study.md); options override it");
  c->add_option("--states", o->states, "Comma-separated states (default: DHi,DHo,DLi,DLo,LLi,LLo)")->delimiter(',');
  c->add_option("--samples", o->samples, "Samples per state (default 1)")->check(positive_integer());
  c->add_option("--n", o->n, "Grains per sample (default 1000)")->check(positive_integer());
  c->add_option("--seed", o->first_seed, "Seed of the first sample; the others follow (default 1)");
  c->add_option("--sigma1", o->sigma1, "Comma-separated loading levels [Pa] (default: the seed's 1e4 ... 3.12e7)")
      ->delimiter(',');
  c->add_flag("--no-unload", o->no_unload, "Loading branch only");
  c->add_option("--laws", o->laws, "Comma-separated contact laws of the moduli (default: hertz,linear)")->delimiter(',');
  c->add_flag("--fixed-shear", o->fixed_shear,
              "Hold the shear strains instead of imposing zero shear stress (prepare --fixed-shear)");
  c->add_flag("--axial-dilation", o->axial_dilation,
              "DLo dilated along axis 1 only, the former DLo (prepare --axial-dilation)");
  c->add_flag("--damped-dynamics", o->damped_dynamics,
              "Frictionless stages by damped dynamics instead of FIRE, the former route (prepare --damped-dynamics)");
  c->add_option("--dt-fraction", o->time_step_fraction,
                "Time step of preparation and path, as a fraction of min sqrt(m*/K_N) (default 0.2)");
  c->add_option("--preparation-inertia", o->preparation_inertia, "Inertia number of the preparation (default 1e-3)")->check(positive_number());
  c->add_option("--path-inertia", o->path_inertia, "Inertia number of the path (default 1e-3)")->check(positive_number());
  c->add_option("--stabilization", o->stabilization_steps, "Steps at fixed stress before a level is stored (default 2000)");
  c->add_option("--solver", o->solver, "Solver of the moduli: direct or iterative (default direct)");
  c->add_option("--jobs", o->jobs, "Series run side by side (default: the cores, at most the series)");
  c->add_flag("--no-plots", o->no_plots, "No figures");
  c->add_option("--python", o->python, "Python with matplotlib for the figures")->capture_default_str();
  c->add_option("--plot-script", o->plot_script, "The figures' script")->capture_default_str();
  c->add_flag("--quiet", o->quiet, "No progress on stderr");
  c->callback([o, &mpi] { run_study(*o, mpi); });
}

}  // namespace granet::apps
