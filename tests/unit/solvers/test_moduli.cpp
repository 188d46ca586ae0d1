// The moduli C = (k - L K~^{-1} L^T)/Omega: exact lattice values, an independent dense
// reference, the stress route, invariances, floppy modes; each on 1 and 2 ranks.
#include <gtest/gtest.h>

#include <Teuchos_ParameterList.hpp>
#include <Teuchos_DefaultMpiComm.hpp>
#include <Tpetra_Core.hpp>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <numeric>
#include <random>
#include <utility>

#include "dense_moduli.hpp"
#include "granet/core/error.hpp"
#include "granet/core/hertz_mindlin.hpp"
#include "granet/solvers/schur_complement.hpp"
#include "lattice_factory.hpp"

namespace granet::solvers {
namespace {

struct Computed {
  Matrix6 c, voigt;
  double symmetry_error;
  SolveReport report;
  std::size_t two_coordinated;
};

Computed moduli(const Packing& p, const Teuchos::ParameterList& parameters = {},
                const network::ContactLawOptions& law = {}, tpetra::CommPtr comm = Tpetra::getDefaultComm()) {
  const network::ContactNetwork net = network::build_contact_network(p);
  const network::ElasticSystem system = network::assemble_elastic_system(comm, p, net, law);
  const SchurComplement s = schur_complement(system, parameters);
  return {s.moduli, s.voigt, s.symmetry_error, s.report, system.n_two_coordinated};
}

double relative_difference(const Matrix6& a, const Matrix6& b) {
  return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}

Teuchos::ParameterList with(const std::string& solver, const std::string& factorization = "cholmod") {
  Teuchos::ParameterList p;
  p.set("Solver", solver);
  p.sublist("Direct").set("Factorization", factorization);
  return p;
}

TEST(Moduli, FccUnderIsotropicCompressionEqualsItsClosedForm) {
  const double d = 1e-3, delta = 1e-3;
  const Packing p = testing::face_centred_cubic(3, d, delta);
  const Computed m = moduli(p);
  const HertzMindlinLaw law(p.material);
  const double kn = law.normal_stiffness(d, d * delta), kt = law.tangential_stiffness(kn);
  const double a = std::sqrt(2.0) * d * (1 - delta);  // cubic lattice constant
  Matrix6 expected = Matrix6::Zero();
  expected.topLeftCorner<3, 3>().setConstant((kn - kt) / a);
  expected.diagonal() << 2 * (kn + kt) / a, 2 * (kn + kt) / a, 2 * (kn + kt) / a, (kn + kt) / a, (kn + kt) / a,
      (kn + kt) / a;
  EXPECT_LT(relative_difference(m.c, expected), 1e-10) << m.c;
  EXPECT_LT(relative_difference(m.voigt, expected), 1e-12);  // a Bravais lattice relaxes affinely
  EXPECT_LT(m.report.residual, 1e-10);
}

class AgainstDenseReference : public ::testing::TestWithParam<int> {};

TEST_P(AgainstDenseReference, PerturbedLatticesAgreeToTenDigits) {
  const int seed = GetParam();
  const Packing p = testing::perturbed_fcc(2, 1e-3, 3e-3, 0.02, 0.004, static_cast<unsigned>(seed));
  for (const auto law : {network::ContactLaw::hertz, network::ContactLaw::linear}) {
    network::ContactLawOptions options;
    options.law = law;
    const Computed m = moduli(p, {}, options);
    const testing::DenseModuli reference = testing::dense_moduli(p, network::build_contact_network(p), options);
    EXPECT_LT(relative_difference(m.c, reference.moduli), 1e-10) << "law " << network::contact_law_name(law);
    EXPECT_LT(relative_difference(m.voigt, reference.voigt), 1e-12);
    EXPECT_LT(m.symmetry_error, 1e-12);
    // Positive definite, and below the Voigt bound as quadratic forms.
    const Eigen::SelfAdjointEigenSolver<Matrix6> c_eig(0.5 * (m.c + m.c.transpose()));
    EXPECT_GT(c_eig.eigenvalues().minCoeff(), 0.0);
    const Eigen::SelfAdjointEigenSolver<Matrix6> gap(m.voigt - 0.5 * (m.c + m.c.transpose()));
    EXPECT_GT(gap.eigenvalues().minCoeff(), -1e-10 * m.c.norm());
  }
}

INSTANTIATE_TEST_SUITE_P(Seeds, AgainstDenseReference, ::testing::Values(1, 2, 3));

TEST(Moduli, AllRanksAndOneRankAgree) {
  // Under mpiexec -np 2 this compares the distributed result with each rank's own serial one.
  const Packing p = testing::perturbed_fcc(3, 1e-3, 3e-3, 0.02, 0.004, 17);
  const auto self = Teuchos::rcp(new Teuchos::MpiComm<int>(MPI_COMM_SELF));
  for (const auto& [solver, factorization] : {std::pair<const char*, const char*>{"direct", "cholmod"},
                                              {"direct", "mumps"},
                                              {"iterative", "cholmod"}}) {
    const Matrix6 all = moduli(p, with(solver, factorization)).c;
    const Matrix6 one = moduli(p, with(solver, factorization), {}, self).c;
    EXPECT_LT(relative_difference(all, one), 1e-10) << solver << " " << factorization;
  }
}

TEST(Moduli, StrainAndStressRoutesAgree) {
  const auto comm = Tpetra::getDefaultComm();
  const Packing p = testing::perturbed_fcc(2, 1e-3, 3e-3, 0.02, 0.004, 5);
  const network::ContactNetwork net = network::build_contact_network(p);
  const network::ElasticSystem system = network::assemble_elastic_system(comm, p, net, {});
  const SchurComplement s = schur_complement(system, Teuchos::ParameterList{});
  // The stress route's full K puts the six strain rows on rank 0 beside its grain rows: MUMPS
  // takes them where they are.
  for (const char* factorization : {"cholmod", "mumps"}) {
    const Matrix6 compliance = compliance_by_stress_route(system, with("direct", factorization));
    EXPECT_LT((s.moduli * compliance - Matrix6::Identity()).cwiseAbs().maxCoeff(), 1e-9) << factorization;
  }
}

TEST(Moduli, InvariantUnderRelabellingAndTranslation) {
  const Packing p = testing::perturbed_fcc(2, 1e-3, 3e-3, 0.02, 0.004, 8);
  const Matrix6 reference = moduli(p).c;
  // Relabel: a random permutation of the grains (ids follow).
  std::vector<std::size_t> order(p.n_grains());
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), std::mt19937(3));
  Packing relabelled;
  relabelled.cell = p.cell;
  for (std::size_t k : order) relabelled.add_grain(p.id[k], p.position[k], p.diameter[k]);
  EXPECT_LT(relative_difference(moduli(relabelled).c, reference), 1e-10);
  // Translate every grain by the same vector (and wrap).
  Packing moved = p;
  for (auto& r : moved.position) r += Eigen::Vector3d(0.37e-3, -1.1e-3, 2.9e-3);
  moved.wrap_into_cell();
  EXPECT_LT(relative_difference(moduli(moved).c, reference), 1e-10);
}

TEST(Moduli, DiamondRelaxesNonAffinelyUnderShearWithFloppyModes) {
  const Packing p = testing::diamond(2, 1e-3, 1e-3);
  const Computed m = moduli(p);
  const testing::DenseModuli reference = testing::dense_moduli(p, network::build_contact_network(p), {});
  EXPECT_GT(reference.n_zero_modes, 6);  // translations, staggered rotations and more
  EXPECT_LT(relative_difference(m.c, reference.moduli), 1e-10);
  // Shear moves the two FCC sublattices against each other (internal strain): C44 drops 0.83 %
  // below Voigt with these Hertz-Mindlin contacts, while uniaxial strain along a cube axis, by
  // symmetry, relaxes nothing.
  EXPECT_LT(m.c(3, 3), (1.0 - 5e-3) * m.voigt(3, 3)) << "C44 " << m.c(3, 3) << " vs Voigt " << m.voigt(3, 3);
  EXPECT_LT(std::abs(m.c(0, 0) - m.voigt(0, 0)), 1e-10 * m.voigt(0, 0));
  EXPECT_LT(m.report.residual, 1e-10);
}

TEST(Moduli, TwoCoordinatedGrainAndBipartiteRotationsAreHandled) {
  const Packing p = testing::simple_cubic_with_two_coordinated_grain(4, 1e-3, 2e-3, 21);
  const Computed m = moduli(p);
  EXPECT_EQ(m.two_coordinated, 1u);
  const testing::DenseModuli reference = testing::dense_moduli(p, network::build_contact_network(p), {});
  // 3 translations, 1 floppy grain; the lattice is bipartite (n even) but the small grain
  // breaks the staggered counter-rotations of equal spheres only where it sits.
  EXPECT_GE(reference.n_zero_modes, 4);
  EXPECT_LT(relative_difference(m.c, reference.moduli), 1e-10);
}

TEST(Moduli, SolversAgree) {
  const Packing p = testing::perturbed_fcc(2, 1e-3, 3e-3, 0.02, 0.004, 13);
  const Matrix6 cholmod = moduli(p, with("direct")).c;
  const Computed klu2 = moduli(p, with("direct", "klu2"));
  EXPECT_EQ(klu2.report.name, "direct:klu2");
  EXPECT_LT(relative_difference(klu2.c, cholmod), 1e-10);
  const Computed mumps = moduli(p, with("direct", "mumps"));
  EXPECT_LT(relative_difference(mumps.c, cholmod), 1e-10);
  const Computed cg = moduli(p, with("iterative"));
  EXPECT_LT(cg.report.residual, 1e-9);
  EXPECT_LT(relative_difference(cg.c, cholmod), 1e-8);
}

// MUMPS factors K~ + alpha diag(K~) where it lies, over every rank (under mpiexec -np 2, the
// distributed factorization); the refinement on the exact K~ makes it agree with the dense
// reference to 1e-10, floppy modes and two-coordinated spins included.
TEST(Moduli, MumpsMatchesTheDenseReferenceWithFloppyModes) {
  const std::vector<Packing> packings = {testing::perturbed_fcc(2, 1e-3, 3e-3, 0.02, 0.004, 1),
                                         testing::diamond(2, 1e-3, 1e-3),
                                         testing::simple_cubic_with_two_coordinated_grain(4, 1e-3, 2e-3, 21)};
  for (std::size_t k = 0; k < packings.size(); ++k) {
    const Computed m = moduli(packings[k], with("direct", "mumps"));
    EXPECT_EQ(m.report.name.rfind("direct:mumps (", 0), 0u) << m.report.name;
    EXPECT_LT(m.report.residual, 1e-12) << "packing " << k;
    const testing::DenseModuli reference =
        testing::dense_moduli(packings[k], network::build_contact_network(packings[k]), {});
    EXPECT_LT(relative_difference(m.c, reference.moduli), 1e-10) << "packing " << k;
    EXPECT_LT(m.symmetry_error, 1e-12) << "packing " << k;
  }
}

// The block low-rank option reaches MUMPS and the moduli stay exact. At this size MUMPS
// compresses no front (they are too small), so the approximation and its refinement are not
// exercised here: at 16 000 grains (docs/benchmarks.md) the low-rank factors took 3 refinement
// steps where the full-rank ones took 2, to the same C.
TEST(Moduli, MumpsLowRankOptionKeepsTheExactModuli) {
  const Packing p = testing::perturbed_fcc(3, 1e-3, 3e-3, 0.02, 0.004, 29);
  const Computed full = moduli(p, with("direct", "mumps"));
  Teuchos::ParameterList low = with("direct", "mumps");
  low.sublist("Direct").sublist("MUMPS").set("Low Rank Tolerance", 1e-4);
  const Computed compressed = moduli(p, low);
  EXPECT_NE(compressed.report.name.find(", low rank)"), std::string::npos) << compressed.report.name;
  EXPECT_LT(compressed.report.residual, 1e-12);
  EXPECT_LT(relative_difference(compressed.c, full.c), 1e-10);
}

TEST(Moduli, MumpsRejectsAnOrderingItDoesNotHave) {
  const Packing p = testing::perturbed_fcc(2, 1e-3, 3e-3, 0.02, 0.004, 13);
  Teuchos::ParameterList metis = with("direct", "mumps");
  metis.sublist("Direct").sublist("MUMPS").set("Ordering", "metis");
  try {
    moduli(p, metis);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'Direct/MUMPS/Ordering' must be auto, amd, amf, pord or qamd, got 'metis'"),
              std::string::npos)
        << e.what();
  }
}

TEST(Moduli, LinearLawScalesWithItsStiffness) {
  const Packing p = testing::perturbed_fcc(2, 1e-3, 3e-3, 0.02, 0.004, 4);
  network::ContactLawOptions linear;
  linear.law = network::ContactLaw::linear;
  linear.linear_normal_stiffness = 1e5;
  const Matrix6 soft = moduli(p, {}, linear).c;
  linear.linear_normal_stiffness = 3e5;
  EXPECT_LT(relative_difference(moduli(p, {}, linear).c, 3.0 * soft), 1e-10);
}

TEST(Moduli, FailedResidualIsAnErrorNotAResult) {
  const Packing p = testing::perturbed_fcc(2, 1e-3, 3e-3, 0.02, 0.004, 6);
  Teuchos::ParameterList p_list = with("iterative");
  p_list.sublist("Iterative").sublist("Belos").set("Maximum Iterations", 2);
  EXPECT_THROW(moduli(p, p_list), NumericalError);
}

}  // namespace
}  // namespace granet::solvers
