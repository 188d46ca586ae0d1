#include "engine_options.hpp"

#include <cmath>

#include "granet/core/error.hpp"

namespace granet::apps {

void EngineOptions::declare(CLI::App& command) {
  auto& p = parameters;
  command.add_option("--damping", p.normal_damping, "Normal viscous damping, fraction of critical")->capture_default_str();
  command.add_option("--tangential-damping", p.tangential_damping, "Tangential viscous damping, fraction of critical")
      ->capture_default_str();
  // --global-damping: the former name, kept as an alias.
  command.add_option("--local-damping,--global-damping", p.local_damping, "Cundall's local damping fraction, 0 = off")
      ->capture_default_str();
  command.add_flag("--no-unloading-rescale{false}", p.tangential_unloading_rescale,
                   "Keep the tangential force when a contact unloads instead of scaling it by K_T,new/K_T,old");
  command.add_option("--dt-fraction", p.time_step_fraction, "Time step as a fraction of min sqrt(m*/K_N)")
      ->capture_default_str();
  command.add_option("--skin", p.skin_fraction, "Verlet skin, fraction of the smallest diameter")->capture_default_str();
  command.add_option("--cell-mass", p.cell_mass_factor, "Cell inertia, in units of the total grain mass")->capture_default_str();
  command.add_option("--cell-damping", p.cell_damping, "Cell damping, fraction of critical")->capture_default_str();
  command.add_option("--threads", p.threads, "Threads of the force loop; 0 = 1 (a second thread pays only on dense fixed-cell or minimised runs, docs/benchmarks.md; bitwise reproducible for a given count)")
      ->capture_default_str();
  command.add_option("--max-strain-rate", p.max_strain_rate, "Cap on the strain rate of stress-controlled directions [1/s]");
  auto& c = relaxation.criteria;
  command.add_option("--force-tol", c.force, "Equilibrium: max |net force| / <F_N>")->capture_default_str();
  command.add_option("--torque-tol", c.torque, "Equilibrium: max |net torque| / (<F_N> <D>)")->capture_default_str();
  command.add_option("--stress-tol", c.stress, "Equilibrium: relative stress error on imposed directions")
      ->capture_default_str();
  command.add_option("--kinetic-tol", c.kinetic, "Equilibrium: kinetic energy per grain / elastic energy per contact")
      ->capture_default_str();
  command.add_option("--max-steps", relaxation.max_steps, "Give up after this many steps")->capture_default_str();
}

void ImposedState::declare(CLI::App& command) {
  auto* p = command.add_option("--pressure", pressure, "Isotropic pressure to impose [Pa]");
  auto* s = command.add_option("--sigma", sigma, "Stresses to impose [Pa]: s11,s22,s33 (no shear stress) or all six, s11,s22,s33,s23,s31,s12")
                ->delimiter(',')
                ->expected(3, 6);
  auto* o = command.add_option("--oedometric", oedometric, "Oedometric state: s11 imposed [Pa], eps22 = eps33 = 0");
  p->excludes(s)->excludes(o);
  s->excludes(o);
  command.add_flag("--fixed-shear", fixed_shear,
                   "Hold the shear strains (the cell does not tilt) instead of imposing the shear stresses");
}

dynamics::CellControl ImposedState::control() const {
  const dynamics::CellControl c = normal_control();
  GRANET_REQUIRE(!fixed_shear || sigma.size() != 6,
                 "option --fixed-shear: it holds the shear strains, so --sigma takes three values, not six");
  return fixed_shear ? c.with_fixed_shear() : c;
}

dynamics::CellControl ImposedState::normal_control() const {
  auto positive = [](double v, const char* what) {
    GRANET_REQUIRE(std::isfinite(v) && v > 0.0, std::string("option ") + what + ": the stress must be positive and finite");
  };
  if (pressure) {
    positive(*pressure, "--pressure");
    return dynamics::CellControl::isotropic(*pressure);
  }
  if (!sigma.empty()) {
    GRANET_REQUIRE(sigma.size() == 3 || sigma.size() == 6,
                   "option --sigma: expected three values s11,s22,s33 or six, s11,s22,s33,s23,s31,s12");
    for (std::size_t k = 0; k < 3; ++k) positive(sigma[k], "--sigma");
    Eigen::Matrix<double, 6, 1> voigt = Eigen::Matrix<double, 6, 1>::Zero();
    for (std::size_t k = 0; k < sigma.size(); ++k) {
      GRANET_REQUIRE(std::isfinite(sigma[k]), "option --sigma: the stresses must be finite");
      voigt[static_cast<Eigen::Index>(k)] = sigma[k];
    }
    return dynamics::CellControl::stress_tensor(voigt);
  }
  if (oedometric) {
    positive(*oedometric, "--oedometric");
    return dynamics::CellControl::oedometric(*oedometric);
  }
  throw InputError("relax: say what to impose: --pressure P, --sigma s11,s22,s33[,s23,s31,s12] or --oedometric s11");
}

}  // namespace granet::apps
