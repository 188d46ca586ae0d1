// Eigenmodes and floppy modes of contact networks with exact answers: the lattice dispersion of
// simple cubic and FCC crystals at the wavevectors of the periodic cell, hand-built networks
// with known kernels, Anasazi against the dense reference, each on 1 and 2 ranks.
#include <gtest/gtest.h>

#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_DefaultMpiComm.hpp>
#include <Tpetra_Core.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_MultiVector.hpp>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <complex>
#include <fstream>
#include <numeric>

#include "granet/core/error.hpp"
#include "granet/core/grain_inertia.hpp"
#include "granet/core/hertz_mindlin.hpp"
#include "granet/solvers/floppy_modes.hpp"
#include "granet/solvers/vibration_modes.hpp"
#include "lattice_factory.hpp"
#include "rigid_body_modes.hpp"

namespace granet::solvers {
namespace {

struct Analysis {
  network::VibrationSystem system;
  network::StructuralKernel kernel;
  ModeSpectrum spectrum;
  FloppyReport floppy;
};

Analysis analyse(const Packing& p, const network::VibrationOptions& vibration = {}, ModesOptions modes = {},
                 tpetra::CommPtr comm = Tpetra::getDefaultComm()) {
  Analysis a;
  a.system = network::assemble_vibration_system(comm, p, network::build_contact_network(p), vibration);
  a.kernel = network::structural_kernel(p, a.system.springs, a.system.dofs, vibration, a.system.scale);
  a.spectrum = compute_modes(a.system, a.kernel, modes);
  a.floppy = floppy_report(p, a.system, a.kernel, a.spectrum);
  return a;
}

network::VibrationOptions all_springs() {
  network::VibrationOptions o;
  o.springs = network::SpringSet::all;
  return o;
}

Eigen::Matrix3d cross_matrix(const Eigen::Vector3d& a) {
  Eigen::Matrix3d m;
  m << 0.0, -a[2], a[1], a[2], 0.0, -a[0], -a[1], a[0], 0.0;
  return m;
}

/// omega^2 of a Bravais crystal of equal spheres at wavevector q: the eigenvalues of
/// M^-1/2 K(q) M^-1/2, K(q) = 1/2 sum_n B_n^H P_n B_n over the neighbour vectors b n, with
/// B_n = [(1 - e^{i q.b n}) I, -R (1 + e^{i q.b n}) [n]x] (the relative displacement of the
/// contact, rigidity_block.hpp) and P_n = K_N n n^T + K_T (I - n n^T).
std::vector<double> dispersion(const Eigen::Vector3d& q, const std::vector<Eigen::Vector3d>& neighbours, double bond,
                               double radius, double kn, double kt, double mass, double inertia) {
  using C = std::complex<double>;
  Eigen::Matrix<C, 6, 6> k = Eigen::Matrix<C, 6, 6>::Zero();
  for (const Eigen::Vector3d& n : neighbours) {
    const C phase = std::exp(C(0.0, q.dot(bond * n)));
    Eigen::Matrix<C, 3, 6> b;
    b.leftCols<3>() = (C(1.0) - phase) * Eigen::Matrix3cd::Identity();
    b.rightCols<3>() = -radius * (C(1.0) + phase) * cross_matrix(n).cast<C>();
    const Eigen::Matrix3d p = kn * n * n.transpose() + kt * (Eigen::Matrix3d::Identity() - n * n.transpose());
    k += 0.5 * b.adjoint() * p.cast<C>() * b;
  }
  Eigen::Matrix<double, 6, 1> s;
  s << mass, mass, mass, inertia, inertia, inertia;
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c) k(r, c) /= std::sqrt(s[r] * s[c]);
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix<C, 6, 6>> eigen(k);
  return {eigen.eigenvalues().data(), eigen.eigenvalues().data() + 6};
}

/// The analytic spectrum of an n^3-cell crystal; every q of `grid`^3 points q = 2 pi k / (n a),
/// each counted `weight` times (the FCC grid covers its Brillouin zone twice).
std::vector<double> crystal_spectrum(const Packing& p, const std::vector<Eigen::Vector3d>& neighbours, double bond, int grid,
                                     double cell, int repeats) {
  const double d = p.diameter[0];
  const HertzMindlinLaw law(p.material);
  const double kn = law.normal_stiffness(d, d - bond), kt = law.tangential_stiffness(kn);
  const double mass = grain_mass(p.diameter[0], p.material.density), inertia = grain_moment_of_inertia(mass, p.diameter[0]);
  std::vector<double> out;
  for (int x = 0; x < grid; ++x)
    for (int y = 0; y < grid; ++y)
      for (int z = 0; z < grid; ++z) {
        const Eigen::Vector3d q = 2.0 * M_PI / cell * Eigen::Vector3d(x, y, z);
        for (double v : dispersion(q, neighbours, bond, 0.5 * d, kn, kt, mass, inertia)) out.push_back(v);
      }
  std::sort(out.begin(), out.end());
  std::vector<double> unique;
  for (std::size_t k = 0; k < out.size(); k += static_cast<std::size_t>(repeats)) unique.push_back(out[k]);
  return unique;
}

void expect_same_spectrum(const std::vector<double>& computed, const std::vector<double>& expected, double tolerance) {
  ASSERT_EQ(computed.size(), expected.size());
  const double scale = expected.back();
  double worst = 0.0;
  for (std::size_t k = 0; k < expected.size(); ++k) worst = std::max(worst, std::abs(computed[k] - expected[k]) / scale);
  EXPECT_LT(worst, tolerance);
}

TEST(Modes, SimpleCubicCrystalFollowsItsLatticeDispersion) {
  const int n = 3;
  const double d = 1e-3, delta = 1e-3;
  const Packing p = testing::simple_cubic(n, d, delta);
  const Analysis a = analyse(p);
  std::vector<Eigen::Vector3d> neighbours;
  for (int axis = 0; axis < 3; ++axis)
    for (double sign : {-1.0, 1.0}) neighbours.push_back(sign * Eigen::Vector3d::Unit(axis));
  const double bond = d * (1 - delta);
  expect_same_spectrum(a.spectrum.spectrum, crystal_spectrum(p, neighbours, bond, n, n * bond, 1), 1e-12);
  EXPECT_EQ(a.spectrum.numerical_zero_modes, 3u);  // the translations, q = 0
  EXPECT_EQ(a.floppy.mechanisms, 0u);
  EXPECT_EQ(a.spectrum.modes.size(), 6u * 27u - 3u);
  EXPECT_LT(a.spectrum.max_residual, 1e-13);
}

TEST(Modes, FccCrystalFollowsItsLatticeDispersionWithItsDegeneracies) {
  const int n = 2;
  const double d = 1e-3, delta = 1e-3;
  const Packing p = testing::face_centred_cubic(n, d, delta);
  const Analysis a = analyse(p);
  std::vector<Eigen::Vector3d> neighbours;
  for (int i = 0; i < 3; ++i)
    for (double s1 : {-1.0, 1.0})
      for (double s2 : {-1.0, 1.0}) {
        Eigen::Vector3d v = Eigen::Vector3d::Zero();
        v[i] = s1;
        v[(i + 1) % 3] = s2;
        neighbours.push_back(v / std::sqrt(2.0));
      }
  const double bond = d * (1 - delta), a_cubic = std::sqrt(2.0) * bond;
  // The grid k in [0, 2n)^3 holds each of the 4 n^3 allowed wavevectors twice.
  const std::vector<double> expected = crystal_spectrum(p, neighbours, bond, 2 * n, n * a_cubic, 2);
  expect_same_spectrum(a.spectrum.spectrum, expected, 1e-12);
  // Degeneracies: the computed spectrum has the analytic multiplicity of every frequency.
  auto multiplicity = [](const std::vector<double>& v, double value) {
    return std::count_if(v.begin(), v.end(), [&](double x) { return std::abs(x - value) <= 1e-9 * v.back(); });
  };
  for (double value : {expected[3], expected[expected.size() / 2], expected.back()})
    EXPECT_EQ(multiplicity(a.spectrum.spectrum, value), multiplicity(expected, value));
  EXPECT_EQ(a.spectrum.numerical_zero_modes, 3u);
}

TEST(Modes, SimpleCubicCrystalOfEvenSizeHasGearMechanisms) {
  // Neighbours counter-rotating about an axis (q = (pi, pi, any) / a, rotation about the third
  // axis) roll on each other without slip: 3 n such modes for even n, not explained grain by grain.
  const int n = 4;
  const Packing p = testing::simple_cubic(n, 1e-3, 1e-3);
  const Analysis a = analyse(p);
  EXPECT_EQ(a.spectrum.numerical_zero_modes, 3u + 3u * n);
  EXPECT_EQ(a.floppy.translations, 3u);
  EXPECT_EQ(a.floppy.mechanisms, 3u * n);
  ASSERT_EQ(a.floppy.mechanism_clusters.size(), 1u);
  EXPECT_EQ(a.floppy.mechanism_clusters[0].grains.size(), p.n_grains());
  EXPECT_EQ(a.floppy.mechanism_clusters[0].dimension, 3u * n);
  for (Eigen::Index c = 0; c < a.spectrum.mechanisms.cols(); ++c) {  // pure rotations
    double translation = 0.0;
    for (Eigen::Index r = 0; r < a.spectrum.mechanisms.rows(); ++r)
      if (r % 6 < 3) translation += a.spectrum.mechanisms(r, c) * a.spectrum.mechanisms(r, c);
    EXPECT_LT(translation, 1e-20);
  }
}

TEST(Floppy, DimerHasNineZeroModesAndThreeVibrations) {
  const double d = 1e-3, delta = 1e-3;
  const Packing p = testing::pair(d, delta, Eigen::Vector3d(1.0, 2.0, -0.5));
  const Analysis a = analyse(p, all_springs());
  EXPECT_EQ(a.floppy.one_contact, 2u);
  EXPECT_EQ(a.floppy.one_contact_modes, 6u);  // each grain rotates about the contact point
  EXPECT_EQ(a.floppy.translations, 3u);
  EXPECT_EQ(a.floppy.mechanisms, 0u);
  EXPECT_EQ(a.spectrum.numerical_zero_modes, 9u);
  ASSERT_EQ(a.spectrum.modes.size(), 3u);
  const HertzMindlinLaw law(p.material);
  const double kn = law.normal_stiffness(d, d * delta), m = grain_mass(p.diameter[0], p.material.density);
  // The stretching mode: omega^2 = K_N / (m / 2); it moves both grains equally, no rotation.
  const auto stretch = std::find_if(a.spectrum.modes.begin(), a.spectrum.modes.end(),
                                    [&](const Mode& mode) { return std::abs(mode.eigenvalue / (2 * kn / m) - 1) < 1e-12; });
  ASSERT_NE(stretch, a.spectrum.modes.end());
  EXPECT_NEAR(stretch->rotational_share, 0.0, 1e-14);
  EXPECT_NEAR(stretch->participation, 1.0, 1e-12);
  // On the force-carrying backbone both grains are rattlers: 12 zero modes, nothing in K~.
  const Analysis backbone = analyse(p);
  EXPECT_EQ(backbone.floppy.springless, 2u);
  EXPECT_EQ(backbone.floppy.zero_modes, 12u);
  EXPECT_TRUE(backbone.spectrum.modes.empty());
}

TEST(Floppy, TwoCoordinatedGrainInARigidCageHasOneFloppyMode) {
  const Packing p = testing::simple_cubic_with_two_coordinated_grain(3, 1e-3, 2e-3, 13);
  const Analysis a = analyse(p);
  EXPECT_EQ(a.floppy.two_contact, 1u);
  ASSERT_EQ(a.floppy.two_contact_grains.size(), 1u);
  EXPECT_EQ(a.floppy.two_contact_grains[0], 13u);
  EXPECT_EQ(a.floppy.two_contact_modes, 1u);
  EXPECT_EQ(a.spectrum.numerical_zero_modes, 4u);  // the spin about axis 1 and 3 translations
  EXPECT_EQ(a.floppy.mechanisms, 0u);
  EXPECT_EQ(a.floppy.zero_modes, 4u);
  // The floppy vector is the spin of grain 13 about axis 1: check it is in the numerical kernel.
  const network::LocalKernel& local = a.kernel.local.at(0);
  EXPECT_NEAR(std::abs(local.basis(3, 0)), 1.0, 1e-12);
}

TEST(Floppy, RattlerCarriesSixZeroModes) {
  Packing p = testing::simple_cubic(3, 1e-3, 1e-3);
  p.diameter[13] = 0.5e-3;  // the centre grain, now free in its cage
  for (const auto& vibration : {network::VibrationOptions{}, all_springs()}) {
    const Analysis a = analyse(p, vibration);
    EXPECT_EQ(a.floppy.springless, 1u);
    EXPECT_EQ(a.floppy.springless_grains, std::vector<std::size_t>{13});
    EXPECT_EQ(a.floppy.springless_modes, 6u);
    EXPECT_EQ(a.spectrum.numerical_zero_modes, 3u);
    EXPECT_EQ(a.floppy.zero_modes, 9u);
    EXPECT_EQ(a.floppy.mechanisms, 0u);
  }
}

TEST(Floppy, PeriodicChainHasSpinsTranslationsAndRollingMechanisms) {
  // N grains in a ring: 3N constraints of rank 3N - 1 on 6N unknowns leave 3N + 1 zero modes:
  // N spins about the chain (local), 3 translations, 2N - 2 rolling/bending mechanisms.
  const int n = 4;
  const Packing p = testing::chain(n, 1e-3, 1e-3);
  const Analysis a = analyse(p);
  EXPECT_EQ(a.spectrum.numerical_zero_modes, 3u * n + 1u);
  EXPECT_EQ(a.floppy.two_contact, static_cast<std::size_t>(n));
  EXPECT_EQ(a.floppy.two_contact_modes, static_cast<std::size_t>(n));
  EXPECT_EQ(a.floppy.translations, 3u);
  EXPECT_EQ(a.floppy.mechanisms, 2u * n - 2u);
  ASSERT_EQ(a.floppy.mechanism_clusters.size(), 1u);
  EXPECT_EQ(a.floppy.mechanism_clusters[0].grains.size(), static_cast<std::size_t>(n));
  EXPECT_EQ(a.floppy.hyperstaticity, 1);  // the one self-stress: the same normal force all round
  // Normal springs only: N constraints of rank N - 1 on 3N translations: 2N + 1 zero modes,
  // two per grain across the chain (local) and the translation along it.
  network::VibrationOptions frictionless;
  frictionless.frictionless = true;
  const Analysis f = analyse(p, frictionless);
  EXPECT_EQ(f.spectrum.numerical_zero_modes, 2u * n + 1u);
  EXPECT_EQ(f.floppy.translations, 1u);
  EXPECT_EQ(f.floppy.two_contact_modes, 2u * n);
  EXPECT_EQ(f.floppy.mechanisms, 0u);
  EXPECT_EQ(f.floppy.hyperstaticity, 1);
}

TEST(Floppy, HyperstaticityOfTheFccCrystalAndItsIndependenceOfRattlerContacts) {
  const Packing fcc = testing::face_centred_cubic(2, 1e-3, 1e-3);
  const Analysis a = analyse(fcc);
  const long long n = static_cast<long long>(fcc.n_grains());
  EXPECT_EQ(a.floppy.hyperstaticity, 3 * 6 * n - 6 * n + 3);  // 3 N_c - 6 N + 3, N_c = 6 N
  EXPECT_DOUBLE_EQ(a.floppy.coordination, 12.0);
  // Contacts of grains that carry no force add as many zero modes as constraints: h is the
  // same on the backbone and on every contact.
  const Packing loose = testing::perturbed_fcc(3, 1e-3, 2e-3, 0.06, 0.02, 5);
  const Analysis backbone = analyse(loose), every = analyse(loose, all_springs());
  ASSERT_GT(backbone.floppy.springless, every.floppy.springless);
  EXPECT_EQ(backbone.floppy.hyperstaticity, every.floppy.hyperstaticity);
  EXPECT_EQ(backbone.floppy.mechanisms + backbone.spectrum.structural_zero_modes, backbone.spectrum.numerical_zero_modes);
  EXPECT_EQ(every.floppy.mechanisms + every.spectrum.structural_zero_modes, every.spectrum.numerical_zero_modes);
}

/// A solver parameter file whose multigrid coarsens the test networks (a few hundred unknowns,
/// below the default coarse size of 500, which would make the "V-cycle" one exact solve on one
/// rank): written by rank 0, which alone reads it, under a name of this run's rank count (the
/// one- and two-rank runs of this binary go side by side under ctest -j).
std::string several_levels_parameters() {
  const auto comm = Tpetra::getDefaultComm();
  const std::string path =
      ::testing::TempDir() + "granet_modes_several_levels_np" + std::to_string(comm->getSize()) + ".xml";
  int written = 1;
  if (comm->getRank() == 0) {
    std::ofstream out(path);
    out << "<ParameterList name=\"granet\"><ParameterList name=\"Multigrid\"><ParameterList name=\"MueLu\">"
           "<Parameter name=\"coarse: max size\" type=\"int\" value=\"60\"/>"
           "</ParameterList></ParameterList></ParameterList>\n";
    out.close();
    written = out.good() ? 1 : 0;
  }
  Teuchos::broadcast<int, int>(*comm, 0, 1, &written);
  EXPECT_EQ(written, 1) << path;
  return path;
}

/// N of the preconditioner's name "multigrid: one MueLu V-cycle of N levels ...", 0 if absent.
int levels_of(const std::string& preconditioner) {
  const std::size_t at = preconditioner.find("V-cycle of ");
  return at == std::string::npos ? 0 : std::stoi(preconditioner.substr(at + 11));
}

class MechanismCount : public ::testing::TestWithParam<EigenMethod> {};

TEST_P(MechanismCount, TheIterativeSearchCountsTheMechanismsTheDensePathCounts) {
  // Normal springs only on a loose disordered network, and the gear mechanisms of an even
  // simple cubic crystal (12 of them, one degenerate eigenvalue): the iterative search meets
  // them before any non-zero mode and must grow past them (lobpcg-multigrid: as the lowest
  // eigenvalues of A, where the preconditioner of A + sI amplifies them by 1/s).
  network::VibrationOptions frictionless;
  frictionless.frictionless = true;
  const std::pair<Packing, network::VibrationOptions> cases[] = {
      {testing::perturbed_fcc(3, 1e-3, 5e-4, 0.1, 0.08, 11), frictionless},
      {testing::simple_cubic(4, 1e-3, 1e-3), network::VibrationOptions{}}};
  for (const auto& [p, vibration] : cases) {
    ModesOptions dense, iterative;
    dense.method = EigenMethod::dense;
    iterative.method = GetParam();
    iterative.nev = 1;
    iterative.parameter_file = several_levels_parameters();
    // lobpcg-multigrid's tolerance bounds the residual on A relative to ||A||, and the loose
    // network's lowest mode is 8e-10 ||A||: the default 1e-9 would not pin it down.
    if (GetParam() == EigenMethod::lobpcg_multigrid) iterative.tolerance = 1e-12;
    const Analysis reference = analyse(p, vibration, dense), a = analyse(p, vibration, iterative);
    if (GetParam() == EigenMethod::lobpcg_multigrid) {
      EXPECT_GE(levels_of(a.spectrum.preconditioner), 2) << a.spectrum.preconditioner;
    }
    ASSERT_GE(reference.floppy.mechanisms, 3u);
    EXPECT_EQ(a.floppy.mechanisms, reference.floppy.mechanisms);
    EXPECT_EQ(a.spectrum.numerical_zero_modes, reference.spectrum.numerical_zero_modes);
    EXPECT_EQ(a.floppy.hyperstaticity, reference.floppy.hyperstaticity);
    EXPECT_TRUE(a.spectrum.kernel_complete);
    ASSERT_EQ(a.spectrum.modes.size(), 1u);
    // The loose network's lowest mode is nearly a mechanism (lambda ~ 1e-9 ||A||): both methods
    // know it to rounding of ||A|| only, a few eps ||A||, not to 1e-8 of itself.
    const double lambda = reference.spectrum.modes[0].eigenvalue;
    EXPECT_NEAR(a.spectrum.modes[0].eigenvalue, lambda, 1e-8 * lambda + 1e-15 * reference.system.norm_bound)
        << "lambda / ||A|| " << lambda / reference.system.norm_bound;
    EXPECT_EQ(a.floppy.mechanism_clusters.size(), reference.floppy.mechanism_clusters.size());
  }
}

std::string method_test_name(const ::testing::TestParamInfo<EigenMethod>& info) {
  std::string name = eigen_method_name(info.param);
  name.erase(std::remove(name.begin(), name.end(), '-'), name.end());
  return name;
}

INSTANTIATE_TEST_SUITE_P(Methods, MechanismCount, ::testing::Values(EigenMethod::krylov_schur, EigenMethod::lobpcg_multigrid),
                         method_test_name);

class AnasaziAgainstDense : public ::testing::TestWithParam<EigenMethod> {};

TEST_P(AnasaziAgainstDense, LowestModesAgreeToEightDigits) {
  const Packing p = testing::perturbed_fcc(3, 1e-3, 3e-3, 0.04, 0.01, 3);
  ModesOptions dense;
  dense.method = EigenMethod::dense;
  const Analysis reference = analyse(p, {}, dense);
  ModesOptions iterative;
  iterative.method = GetParam();
  iterative.nev = 12;
  const Analysis a = analyse(p, {}, iterative);
  ASSERT_EQ(a.spectrum.modes.size(), 12u);
  for (std::size_t k = 0; k < 12; ++k) {
    EXPECT_NEAR(a.spectrum.modes[k].eigenvalue / reference.spectrum.modes[k].eigenvalue, 1.0, 1e-8) << "mode " << k;
    EXPECT_NEAR(a.spectrum.modes[k].participation, reference.spectrum.modes[k].participation, 1e-6) << "mode " << k;
    EXPECT_NEAR(a.spectrum.modes[k].rotational_share, reference.spectrum.modes[k].rotational_share, 1e-6) << "mode " << k;
  }
  // ||Op y - mu y|| <= tol mu on the inverted operator bounds ||A y - lambda y|| by about tol ||A||
  // (lobpcg-multigrid: its tolerance is that bound).
  EXPECT_LT(a.spectrum.max_residual, iterative.tolerance);
  EXPECT_EQ(a.spectrum.numerical_zero_modes, reference.spectrum.numerical_zero_modes);
  EXPECT_TRUE(a.spectrum.kernel_complete);
}

INSTANTIATE_TEST_SUITE_P(Methods, AnasaziAgainstDense,
                         ::testing::Values(EigenMethod::krylov_schur, EigenMethod::block_davidson, EigenMethod::lobpcg,
                                           EigenMethod::lobpcg_multigrid),
                         method_test_name);

// Without a factorization on a network with local modes in its kernel (the spins of
// two-coordinated grains, loose frictional FCC), frictionless (3 unknowns per grain, no block
// scaling) and the plain stiffness problem (S = 1): the lowest modes as the dense path has them,
// the preconditioner named, nothing factored.
TEST(Modes, MultigridPreconditionedLobpcgMatchesTheDenseSpectrum) {
  network::VibrationOptions frictionless, stiffness;
  frictionless.frictionless = true;
  stiffness.mass_weighted = false;
  const std::pair<Packing, network::VibrationOptions> cases[] = {
      {testing::perturbed_fcc(3, 1e-3, 2e-3, 0.06, 0.02, 5), network::VibrationOptions{}},
      {testing::perturbed_fcc(3, 1e-3, 3e-3, 0.04, 0.01, 3), frictionless},
      {testing::perturbed_fcc(3, 1e-3, 3e-3, 0.04, 0.01, 3), stiffness}};
  for (const auto& [p, vibration] : cases) {
    ModesOptions dense;
    dense.method = EigenMethod::dense;
    const Analysis reference = analyse(p, vibration, dense);
    if (!vibration.frictionless && vibration.mass_weighted) {
      ASSERT_GT(reference.kernel.local_modes(), 0u);
    }
    ModesOptions lowest;
    lowest.method = EigenMethod::lobpcg_multigrid;
    lowest.nev = 12;
    lowest.parameter_file = several_levels_parameters();
    const Analysis a = analyse(p, vibration, lowest);
    // The stiffness problem's lowest modes lie far below ||A|| (K~ mixes N/m and N m/rad
    // entries, unscaled), so the default residual bound, 1e-11 ||A||, gives them to ~1e-7 of
    // themselves (measured: at most 1.1e-7), where the mass-weighted problem's are to 1e-8.
    const double agreement = vibration.mass_weighted ? 1e-8 : 1e-6;
    EXPECT_GE(levels_of(a.spectrum.preconditioner), 2) << a.spectrum.preconditioner;
    EXPECT_TRUE(a.spectrum.shift_invert_solver.empty());
    EXPECT_GT(a.spectrum.operator_applications, 0);
    ASSERT_EQ(a.spectrum.modes.size(), 12u);
    for (std::size_t k = 0; k < 12; ++k)
      EXPECT_NEAR(a.spectrum.modes[k].eigenvalue / reference.spectrum.modes[k].eigenvalue, 1.0, agreement) << k;
    EXPECT_LT(a.spectrum.max_residual, lowest.tolerance);
    EXPECT_EQ(a.spectrum.numerical_zero_modes, reference.spectrum.numerical_zero_modes);
  }
}

// The preconditioner's near-null space in the coordinates y = S v of A: its translations are zero
// modes of A (mass-weighted, so S is not the identity), with 6 and with 3 unknowns per grain.
TEST(Modes, RigidBodyTranslationsInMassCoordinatesAreZeroModesOfA) {
  const Packing p = testing::perturbed_fcc(3, 1e-3, 3e-3, 0.04, 0.01, 3);
  for (const bool frictionless : {false, true}) {
    network::VibrationOptions vibration;
    vibration.frictionless = frictionless;
    const network::VibrationSystem system =
        network::assemble_vibration_system(Tpetra::getDefaultComm(), p, network::build_contact_network(p), vibration);
    const detail::RigidBodyModes modes = detail::rigid_body_modes(system.cell, system.position, system.dofs, system.layout,
                                                                  system.map, std::nullopt, &system.scale);
    ASSERT_EQ(modes.null_space->getNumVectors(), static_cast<std::size_t>(system.dofs_per_grain()));
    tpetra::MultiVector product(system.map, modes.null_space->getNumVectors());
    system.matrix->apply(*modes.null_space, product);
    std::vector<double> az(3), z(3);
    product.subView(Teuchos::Range1D(0, 2))->norm2(Teuchos::ArrayView<double>(az));
    modes.null_space->subView(Teuchos::Range1D(0, 2))->norm2(Teuchos::ArrayView<double>(z));
    for (int k = 0; k < 3; ++k) {
      ASSERT_GT(z[k], 0.0);
      EXPECT_LT(az[k], 1e-12 * system.norm_bound * z[k]) << "translation " << k << (frictionless ? ", frictionless" : "");
    }
  }
}

TEST(Modes, MultigridPreconditionedLobpcgRefusesAWindow) {
  ModesOptions window;
  window.method = EigenMethod::lobpcg_multigrid;
  window.window = std::make_pair(0.0, 1e6);
  const Packing p = testing::perturbed_fcc(2, 1e-3, 3e-3, 0.04, 0.01, 3);
  EXPECT_THROW(analyse(p, {}, window), InputError);
}

/// The frequencies halfway between modes 40 and 41 and between 70 and 71: a window holding the
/// 30 modes 41 ... 70 of `all`.
std::pair<double, double> window_of_modes_41_to_70(const std::vector<Mode>& all) {
  return {0.5 * (all[40].angular_frequency + all[41].angular_frequency),
          0.5 * (all[70].angular_frequency + all[71].angular_frequency)};
}

TEST(Modes, FrequencyWindowMatchesTheDenseSpectrum) {
  const Packing p = testing::perturbed_fcc(3, 1e-3, 3e-3, 0.04, 0.01, 3);
  ModesOptions dense;
  dense.method = EigenMethod::dense;
  const Analysis reference = analyse(p, {}, dense);
  const auto& all = reference.spectrum.modes;
  ModesOptions window;
  window.method = EigenMethod::krylov_schur;
  window.window = window_of_modes_41_to_70(all);
  const Analysis a = analyse(p, {}, window);
  ASSERT_EQ(a.spectrum.modes.size(), 30u);
  for (std::size_t k = 0; k < 30; ++k) EXPECT_NEAR(a.spectrum.modes[k].eigenvalue / all[41 + k].eigenvalue, 1.0, 1e-8);
  dense.window = window.window;
  EXPECT_EQ(analyse(p, {}, dense).spectrum.modes.size(), 30u);
}

TEST(Modes, KernelPolynomialDensityOfStatesFollowsTheDenseHistogram) {
  const Packing p = testing::perturbed_fcc(3, 1e-3, 3e-3, 0.04, 0.01, 3);
  ModesOptions dense;
  dense.method = EigenMethod::dense;
  const Analysis a = analyse(p, {}, dense);
  const double top = a.spectrum.modes.back().angular_frequency * 1.0001;
  std::vector<double> edges;
  for (int k = 0; k <= 8; ++k) edges.push_back(top * k / 8.0);
  const std::vector<double> exact = frequency_histogram(a.spectrum.modes, edges);
  KpmOptions kpm;
  kpm.moments = 400;
  kpm.vectors = 32;
  const std::vector<double> estimate = kpm_histogram(a.system, a.kernel, edges, kpm);
  const double n = static_cast<double>(a.spectrum.modes.size());
  for (std::size_t b = 0; b < exact.size(); ++b)
    EXPECT_NEAR(estimate[b] / n, exact[b] / n, 0.03) << "bin " << b << ": " << estimate[b] << " vs " << exact[b];
  EXPECT_NEAR(std::accumulate(estimate.begin(), estimate.end(), 0.0), n, 0.01 * n);
}

// The shift-and-invert factored by MUMPS over every rank (under mpiexec -np 2, distributed):
// the lowest modes (A + s I positive definite, SYM = 1) and a window inside the spectrum
// (A - sigma I indefinite, SYM = 2 with pivoting) as the dense path has them.
TEST(Modes, MumpsShiftInvertMatchesTheDenseSpectrum) {
  const Packing p = testing::perturbed_fcc(3, 1e-3, 3e-3, 0.04, 0.01, 3);
  ModesOptions dense;
  dense.method = EigenMethod::dense;
  const Analysis reference = analyse(p, {}, dense);
  const auto& all = reference.spectrum.modes;
  ModesOptions lowest;
  lowest.method = EigenMethod::krylov_schur;
  lowest.nev = 12;
  lowest.factorization = "mumps";
  const Analysis a = analyse(p, {}, lowest);
  EXPECT_EQ(a.spectrum.shift_invert_solver.rfind("direct:mumps (", 0), 0u) << a.spectrum.shift_invert_solver;
  ASSERT_EQ(a.spectrum.modes.size(), 12u);
  for (std::size_t k = 0; k < 12; ++k) EXPECT_NEAR(a.spectrum.modes[k].eigenvalue / all[k].eigenvalue, 1.0, 1e-8) << k;
  EXPECT_LT(a.spectrum.max_residual, lowest.tolerance);
  ModesOptions window = lowest;
  window.window = window_of_modes_41_to_70(all);
  const Analysis w = analyse(p, {}, window);
  EXPECT_EQ(w.spectrum.shift_invert_solver.rfind("direct:mumps (", 0), 0u) << w.spectrum.shift_invert_solver;
  ASSERT_EQ(w.spectrum.modes.size(), 30u);
  for (std::size_t k = 0; k < 30; ++k)
    EXPECT_NEAR(w.spectrum.modes[k].eigenvalue / all[41 + k].eigenvalue, 1.0, 1e-8) << k;
  EXPECT_LT(w.spectrum.max_residual, window.tolerance);
}

TEST(Modes, OneAndTwoRanksAgree) {
  const Packing p = testing::perturbed_fcc(3, 1e-3, 3e-3, 0.04, 0.01, 4);
  const auto self = Teuchos::rcp(new Teuchos::MpiComm<int>(MPI_COMM_SELF));
  for (EigenMethod method : {EigenMethod::dense, EigenMethod::krylov_schur, EigenMethod::lobpcg_multigrid}) {
    ModesOptions options;
    options.method = method;
    options.nev = 8;
    // lobpcg-multigrid's ranks have different aggregates, so different iterates: each ends within
    // its tolerance of the eigenpair, which must be tight for 1e-10 agreement.
    if (method == EigenMethod::lobpcg_multigrid) options.tolerance = 1e-12;
    const Analysis world = analyse(p, {}, options), alone = analyse(p, {}, options, self);
    ASSERT_GE(world.spectrum.modes.size(), 8u);
    for (std::size_t k = 0; k < 8; ++k)
      EXPECT_NEAR(world.spectrum.modes[k].eigenvalue / alone.spectrum.modes[k].eigenvalue, 1.0, 1e-10);
    EXPECT_EQ(world.spectrum.numerical_zero_modes, alone.spectrum.numerical_zero_modes);
    EXPECT_EQ(world.floppy.hyperstaticity, alone.floppy.hyperstaticity);
  }
}

}  // namespace
}  // namespace granet::solvers
