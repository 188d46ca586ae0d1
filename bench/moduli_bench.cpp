// One variant of the moduli benchmark per process (so that peak memory is the variant's own):
// prints one JSON line with its timings, residual, peak memory and two moduli.
//   moduli_bench --write FILE            write the 4000-grain benchmark packing (plain text)
//   moduli_bench VARIANT FILE            run a variant on a packing
// Variants: granet-direct (CHOLMOD, granet's default), granet-klu2, granet-tacho (Amesos2 on
// rank 0), granet-belos-ifpack2, granet-belos-muelu, amesos2-klu2-distributed (Amesos2 KLU2 on
// the distributed matrix, as Amesos2 does it), cholmod-reference (CHOLMOD analyse, factorize and
// six solves of the same K~, nothing else).
#include <Amesos2.hpp>
#include <Teuchos_DefaultMpiComm.hpp>
#include <Teuchos_ParameterList.hpp>
#include <Tpetra_Core.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Import.hpp>
#include <Tpetra_MultiVector.hpp>
#include <suitesparse/cholmod.h>
#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <iostream>
#include <nlohmann/json.hpp>

#include "disordered_packing.hpp"
#include "granet/core/packing_io.hpp"
#include "granet/network/elastic_system.hpp"
#include "granet/solvers/linear_solver.hpp"
#include "granet/solvers/schur_complement.hpp"

namespace {

using namespace granet;
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

double peak_memory_mb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;
}

Teuchos::ParameterList parameters_for(const std::string& variant) {
  Teuchos::ParameterList p = solvers::default_solver_parameters();
  if (variant == "granet-klu2") p.sublist("Direct").set("Factorization", "klu2");
  if (variant == "granet-tacho") p.sublist("Direct").set("Factorization", "tacho");
  if (variant == "granet-belos-ifpack2" || variant == "granet-belos-muelu") p.set("Solver", "iterative");
  if (variant == "granet-belos-muelu") p.sublist("Iterative").set("Preconditioner", "muelu");
  return p;
}

/// CHOLMOD on the gathered K~ + alpha diag(K~) (the matrix granet factors): analyse, factorize,
/// solve six right-hand sides. Timed alone, after gathering.
nlohmann::json cholmod_reference(const network::ElasticSystem& system, double& residual) {
  using tpetra::CrsMatrix;
  const auto comm = system.map->getComm();
  const auto n = system.map->getGlobalNumElements();
  auto root_map = Teuchos::rcp(new tpetra::Map(n, comm->getRank() == 0 ? n : 0, 0LL, comm));
  Tpetra::Import<> importer(system.map, root_map);
  CrsMatrix root(root_map, 0);
  root.doImport(*system.k_tilde, importer, Tpetra::INSERT);
  root.fillComplete();
  tpetra::MultiVector b(root_map, 6);
  b.doImport(*system.l_transpose, importer, Tpetra::INSERT);
  nlohmann::json out;
  if (comm->getRank() != 0) return out;
  cholmod_common common;
  cholmod_l_start(&common);
  cholmod_sparse* a = cholmod_l_allocate_sparse(n, n, root.getNodeNumEntries() + n, 1, 1, 1, CHOLMOD_REAL, &common);
  auto* p = static_cast<SuiteSparse_long*>(a->p);
  auto* idx = static_cast<SuiteSparse_long*>(a->i);
  auto* x = static_cast<double*>(a->x);
  SuiteSparse_long k = 0;
  for (std::size_t r = 0; r < n; ++r) {
    p[r] = k;
    CrsMatrix::local_inds_host_view_type cols;
    CrsMatrix::values_host_view_type vals;
    root.getLocalRowView(static_cast<int>(r), cols, vals);
    std::vector<std::pair<long, double>> row;
    for (std::size_t q = 0; q < cols.extent(0); ++q) {
      const long c = root.getColMap()->getGlobalElement(cols(q));
      if (c > static_cast<long>(r)) continue;  // upper triangle, as granet passes it
      row.emplace_back(c, c == static_cast<long>(r) ? vals(q) * (1 + 1e-12) : vals(q));
    }
    std::sort(row.begin(), row.end());
    for (auto& [c, v] : row) {
      idx[k] = c;
      x[k++] = v;
    }
  }
  p[n] = k;
  cholmod_dense* rhs = cholmod_l_allocate_dense(n, 6, n, CHOLMOD_REAL, &common);
  {
    auto view = b.getLocalViewHost(Tpetra::Access::ReadOnly);
    for (int j = 0; j < 6; ++j)
      for (std::size_t i = 0; i < n; ++i) static_cast<double*>(rhs->x)[j * n + i] = view(i, j);
  }
  const auto start = Clock::now();
  cholmod_factor* factor = cholmod_l_analyze(a, &common);
  const double analyse = since(start);
  cholmod_l_factorize(a, factor, &common);
  const double factorize = since(start) - analyse;
  cholmod_dense* solution = cholmod_l_solve(CHOLMOD_A, factor, rhs, &common);
  const double total = since(start);
  // Residual of the unregularised system, for the record.
  double one[2] = {1, 0}, minus[2] = {-1, 0};
  cholmod_dense* r = cholmod_l_copy_dense(rhs, &common);
  cholmod_l_sdmult(a, 0, minus, one, solution, r, &common);
  residual = cholmod_l_norm_dense(r, 1, &common) / cholmod_l_norm_dense(rhs, 1, &common);
  out = {{"analyse_seconds", analyse}, {"factorize_seconds", factorize}, {"solve_seconds", total - analyse - factorize},
         {"setup_seconds", analyse + factorize}, {"nnz_factor", factor->is_super ? factor->xsize : factor->nzmax},
         {"total_seconds", total}};
  cholmod_l_free_dense(&r, &common);
  cholmod_l_free_dense(&solution, &common);
  cholmod_l_free_dense(&rhs, &common);
  cholmod_l_free_factor(&factor, &common);
  cholmod_l_free_sparse(&a, &common);
  cholmod_l_finish(&common);
  return out;
}

/// Amesos2 KLU2 straight on the distributed K~ (its own gathering), with the regularised
/// diagonal, to check what it returns on several ranks.
nlohmann::json amesos2_distributed(const network::ElasticSystem& system, double& residual) {
  auto a = Teuchos::rcp(new tpetra::CrsMatrix(*system.k_tilde, Teuchos::Copy));
  a->resumeFill();
  for (std::size_t r = 0; r < a->getNodeNumRows(); ++r) {
    tpetra::CrsMatrix::local_inds_host_view_type cols;
    tpetra::CrsMatrix::values_host_view_type vals;
    a->getLocalRowView(static_cast<int>(r), cols, vals);
    const int diag = a->getColMap()->getLocalElement(a->getRowMap()->getGlobalElement(static_cast<int>(r)));
    for (std::size_t q = 0; q < cols.extent(0); ++q)
      if (cols(q) == diag) a->replaceLocalValues(static_cast<int>(r), Teuchos::tuple<int>(diag), Teuchos::tuple<double>(vals(q) * (1 + 1e-12)));
  }
  a->fillComplete();
  auto x = Teuchos::rcp(new tpetra::MultiVector(system.map, 6));
  const auto start = Clock::now();
  auto solver = Amesos2::create<tpetra::CrsMatrix, tpetra::MultiVector>("KLU2", a, x, system.l_transpose);
  solver->symbolicFactorization().numericFactorization();
  const double setup = since(start);
  solver->solve();
  const double total = since(start);
  residual = solvers::relative_residual(*system.k_tilde, *x, *system.l_transpose);
  return {{"setup_seconds", setup}, {"solve_seconds", total - setup}, {"total_seconds", total}};
}

}  // namespace

/// Reads the JSON lines of a run and prints the markdown table: medians over repetitions, and
/// each variant's total time relative to the CHOLMOD reference on one rank.
int report(const std::string& path) {
  std::ifstream in(path);
  std::map<std::pair<int, std::string>, std::vector<nlohmann::json>> runs;
  std::vector<std::pair<int, std::string>> order;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] != '{') continue;  // only result lines; libraries may chatter
    const auto j = nlohmann::json::parse(line);
    const auto key = std::make_pair(j.value("ranks", 1), j.value("variant", std::string("?")));
    if (!runs.count(key)) order.push_back(key);
    runs[key].push_back(j);
  }
  auto median = [](std::vector<double> v) {
    if (v.empty()) return std::nan("");
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  auto field = [&](const std::vector<nlohmann::json>& rs, const char* name) {
    std::vector<double> v;
    for (const auto& r : rs)
      if (r.contains(name) && r[name].is_number()) v.push_back(r[name].get<double>());
    return median(v);
  };
  auto total = [&](const std::vector<nlohmann::json>& rs) {
    const double pipeline = field(rs, "pipeline_seconds");
    return std::isnan(pipeline) ? field(rs, "total_seconds") : pipeline;
  };
  const double reference = total(runs[{1, "cholmod-reference"}]);
  std::printf("| variant | ranks | setup s | solve s | total s | total / CHOLMOD | peak MB | residual | note |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  for (const auto& key : order) {
    const auto& rs = runs[key];
    std::string note;
    for (const auto& r : rs)
      if (r.contains("error")) note = r["error"].get<std::string>();
    auto cell = [](double v, const char* format) {
      if (std::isnan(v)) return std::string("-");
      char text[32];
      std::snprintf(text, sizeof text, format, v);
      return std::string(text);
    };
    std::printf("| %s | %d | %s | %s | %s | %s | %s | %s | %s |\n", key.second.c_str(), key.first,
                cell(field(rs, "setup_seconds"), "%.3f").c_str(), cell(field(rs, "solve_seconds"), "%.3f").c_str(),
                cell(total(rs), "%.3f").c_str(), cell(total(rs) / reference, "%.2f").c_str(),
                cell(field(rs, "peak_memory_mb"), "%.0f").c_str(), cell(field(rs, "residual"), "%.1e").c_str(),
                note.substr(0, 90).c_str());
  }
  return 0;
}

int main(int argc, char** argv) {
  if (argc == 3 && std::string(argv[1]) == "--report") return report(argv[2]);
  Tpetra::ScopeGuard scope(&argc, &argv);
  const auto comm = Tpetra::getDefaultComm();
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (args.size() == 2 && args[0] == "--write") {
    if (comm->getRank() == 0) write_plain_text(args[1], bench::disordered_packing(10, 0.03, 2017));
    return 0;
  }
  if (args.size() != 2) {
    std::cerr << "usage: moduli_bench --write FILE | moduli_bench VARIANT FILE\n";
    return 2;
  }
  const std::string variant = args[0];
  nlohmann::json out{{"variant", variant}, {"ranks", comm->getSize()}};
  try {
    const auto start = Clock::now();
    const Packing packing = read_packing(args[1]).packing;
    const network::ContactNetwork net = network::build_contact_network(packing);
    const double contacts_seconds = since(start);
    const network::ElasticSystem system = network::assemble_elastic_system(comm, packing, net, {});
    out["contacts_seconds"] = contacts_seconds;
    out["assembly_seconds"] = since(start) - contacts_seconds;
    out["n_dofs"] = system.dofs.n_dofs();
    out["nnz"] = system.k_tilde->getGlobalNumEntries();
    out["n_contacts"] = system.n_contacts;
    out["z"] = 2.0 * system.n_contacts / packing.n_grains();
    double residual = 0;
    if (variant == "cholmod-reference") {
      out.update(cholmod_reference(system, residual));
    } else if (variant == "amesos2-klu2-distributed") {
      out.update(amesos2_distributed(system, residual));
    } else {
      const auto solve_start = Clock::now();
      const solvers::SchurComplement s = solvers::schur_complement(system, parameters_for(variant));
      out["setup_seconds"] = s.report.setup_seconds;
      out["solve_seconds"] = s.report.solve_seconds;
      out["iterations"] = s.report.iterations;
      out["C11"] = s.moduli(0, 0);
      out["C44"] = s.moduli(3, 3);
      out["schur_seconds"] = since(solve_start);
      residual = s.report.residual;
      out["pipeline_seconds"] = since(start);
    }
    out["residual"] = residual;
  } catch (const std::exception& e) {
    out["error"] = e.what();
  }
  out["peak_memory_mb"] = peak_memory_mb();
  if (comm->getRank() == 0) std::cout << out.dump() << std::endl;
  return 0;
}
