// Errors of the `granet` command as a user meets them (docs/errors.md): bad options, a failure
// on one MPI rank only, a DEM run that blows up, outputs that cannot be written, misspelled
// solver parameters, and the exit status and the single message of each.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "cli_runner.hpp"
#include "granet/core/packing_io.hpp"
#include "lattice_factory.hpp"

namespace granet {
namespace {

using testing::granet_command;
using testing::run;

/// 32 grains of a compressed fcc crystal: moduli and modes in well under a second.
std::string crystal() {
  static const std::string path = [] {
    const std::string p = testing::scratch_path("errors-fcc.txt");
    write_plain_text(p, testing::face_centred_cubic(2, 1e-3, 1e-3));
    return p;
  }();
  return path;
}

/// Under mpiexec -np 2, with `environment` (VAR=value ...) set for both ranks; `timeout` turns
/// a hang into a failure (status 124) instead of a stuck test.
std::string two_ranks(const std::string& arguments, const std::string& environment = "") {
  return "timeout 120 env " + environment + " " + std::string(GRANET_MPIEXEC) + " -np 2 --oversubscribe " +
         granet_command(arguments);
}

std::size_t count(const std::string& text, const std::string& fragment) {
  std::size_t n = 0;
  for (auto at = text.find(fragment); at != std::string::npos; at = text.find(fragment, at + 1)) ++n;
  return n;
}

/// The lines granet printed (mpiexec adds its own notes about the status, which are not ours).
std::size_t granet_lines(const std::string& text) { return count(text, "granet: "); }

// ---- bad options -------------------------------------------------------------------------

TEST(ErrorsCli, ARangeCheckIsBadInputInWords) {
  const CommandResult r = run(granet_command("modes " + crystal() + " --nev 0"), true);
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("granet: error: --nev: must be a positive integer, got 0"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("1797"), std::string::npos) << r.out;
  EXPECT_EQ(count(r.out, "\n"), 1u) << r.out;
  const CommandResult t = run(granet_command("modes " + crystal() + " --tolerance -1e-3"), true);
  EXPECT_EQ(t.exit_code, 2) << t.out;
  EXPECT_NE(t.out.find("--tolerance: must be a positive number, got -1e-3"), std::string::npos) << t.out;
}

TEST(ErrorsCli, EveryParseErrorExitsTwoNotCli11sCode) {
  // CLI11's own codes would be 105 (extras), 106 (required), 109 (conversion), 110 (excludes).
  const std::vector<std::string> bad = {"", "moduli", "moduli " + crystal() + " --no-such-option",
                                       "modes " + crystal() + " --nev ten",
                                       "relax " + crystal() + " --pressure 1e5 --sigma 1,2,3 --out x.h5", "no-such-command"};
  for (const std::string& arguments : bad) {
    const CommandResult r = run(granet_command(arguments), true);
    EXPECT_EQ(r.exit_code, 2) << arguments << ": " << r.out;
    EXPECT_EQ(granet_lines(r.out), 1u) << arguments << ": " << r.out;
  }
  for (const char* arguments : {"--help", "--version", "modes --help"})
    EXPECT_EQ(run(granet_command(arguments)).exit_code, 0) << arguments;
}

TEST(ErrorsCli, OnTwoRanksABadOptionIsOneMessageAndStatusTwo) {
  const CommandResult r = run(two_ranks("modes " + crystal() + " --nev 0"), true);
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_EQ(granet_lines(r.out), 1u) << r.out;
}

// ---- a failure on one rank only ----------------------------------------------------------

struct OneRankFailure {
  std::string point, command;
  int status;
  std::string message;
};

TEST(ErrorsCli, AFailureOnOneRankReachesEveryRank) {
  const std::string csv = testing::scratch_path("errors-modes.csv");
  const std::vector<OneRankFailure> cases = {
      {"1:read", "moduli --json " + crystal(), 2, "granet: error: rank 1: injected failure 'read'"},
      {"1:read", "modes --json " + crystal(), 2, "granet: error: rank 1: injected failure 'read'"},
      {"0:factorize", "moduli --json " + crystal(), 4, "granet: numerical error: injected failure 'factorize'"},
      {"0:solve", "moduli --json " + crystal(), 4, "CHOLMOD: the solve returned no solution"},
      {"1:factorize", "moduli --json --solver mumps " + crystal(), 4,
       "granet: numerical error: rank 1: injected failure 'factorize'"},
      {"0:alloc", "modes --json --method dense " + crystal(), 3, "granet: internal error: out of memory"},
      {"0:rename", "modes --json --csv " + csv + " " + crystal(), 6, "granet: I/O error: " + csv + ": cannot write"},
  };
  for (const OneRankFailure& c : cases) {
    const CommandResult r = run(two_ranks(c.command, "GRANET_TEST_FAIL_RANK=" + c.point), true);
    EXPECT_EQ(r.exit_code, c.status) << c.point << " " << c.command << ":\n" << r.out;
    EXPECT_EQ(count(r.out, c.message), 1u) << c.point << ":\n" << r.out;
    EXPECT_EQ(granet_lines(r.out), 1u) << c.point << ":\n" << r.out;
  }
  EXPECT_FALSE(std::filesystem::exists(csv));
  // Unset, the same commands succeed: the injection is the only cause.
  EXPECT_EQ(run(two_ranks("moduli --json " + crystal())).exit_code, 0);
}

// ---- a DEM run that blows up -------------------------------------------------------------

TEST(ErrorsCli, ABlownUpRelaxationStopsWithStatusFourAndWritesNothing) {
  const std::string start = testing::scratch_path("errors-relax-start.txt");
  write_plain_text(start, testing::perturbed_fcc(3, 1e-3, 1.5e-4, 0.001, 5e-5, 3));
  const std::string out = testing::scratch_path("errors-blown-up.h5");
  std::filesystem::remove(out);
  // Damping of 100 x critical, integrated explicitly at the largest step allowed: each step
  // reverses and multiplies the contacts' relative velocities, and within a few steps a grain
  // jumps by more than its radius.
  const CommandResult r = run(granet_command("relax --quiet --pressure 1e5 --damping 100 --dt-fraction 0.5 "
                                             "--max-steps 100000 --out " + out + " " + start),
                              true);
  EXPECT_EQ(r.exit_code, 4) << r.out;
  EXPECT_NE(r.out.find("granet: numerical error: the DEM blew up at step "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(": grain "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("try a smaller --dt-fraction (now 0.5)"), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(out));
}

// ---- outputs that cannot be written ------------------------------------------------------

TEST(ErrorsCli, AnUnwritableOutputIsFoundBeforeTheRunStarts) {
  const std::string missing = testing::scratch_path("no-such-directory") + "/state.h5";
  const std::string not_a_directory = crystal() + "/state.h5";
  const std::vector<std::string> commands = {
      "relax --quiet --pressure 1e5 --out " + missing + " " + crystal(),
      "relax --quiet --pressure 1e5 --out " + not_a_directory + " " + crystal(),
      "prepare --quiet --state LLi --n 4000 --out " + missing, "compress --quiet --out " + missing + " " + crystal(),
      "modes --modes " + missing + " " + crystal()};
  for (const std::string& command : commands) {
    const CommandResult r = run(granet_command(command), true);
    EXPECT_EQ(r.exit_code, 6) << command << ":\n" << r.out;
    EXPECT_NE(r.out.find("granet: I/O error: --"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("/state.h5: "), std::string::npos) << r.out;
    EXPECT_EQ(granet_lines(r.out), 1u) << r.out;
  }
}

TEST(ErrorsCli, AFullDiskIsAnIoErrorNamingThePath) {
  // A file-size limit makes the write fail as a full disk does (EFBIG instead of ENOSPC); the
  // signal that would kill the process at the limit is ignored, so the write returns an error.
  const std::string out = testing::scratch_path("errors-full.h5");
  std::filesystem::remove(out);
  const CommandResult r = run("trap '' XFSZ; ulimit -f 4; " +
                                  granet_command("relax --quiet --pressure 1e5 --max-steps 10 --out " + out + " " +
                                                 std::string(GRANET_EXAMPLE_PACKING)),
                              true);
  EXPECT_EQ(r.exit_code, 6) << r.out;
  EXPECT_NE(r.out.find("granet: I/O error: " + out + ": cannot write"), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(out));
}

// ---- solver parameters -------------------------------------------------------------------

TEST(ErrorsCli, AMisspelledSolverParameterIsNamedWithTheValidKeys) {
  const std::string xml = testing::scratch_path("errors-params.xml");
  std::ofstream(xml) << "<ParameterList>\n  <ParameterList name=\"Direct\">\n"
                        "    <Parameter name=\"Factorisation\" type=\"string\" value=\"cholmod\"/>\n"
                        "  </ParameterList>\n</ParameterList>\n";
  const CommandResult r = run(granet_command("moduli --solver-params " + xml + " " + crystal()), true);
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("unknown key 'Factorisation' in 'Direct'"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("'Factorization'"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace granet
