#!/usr/bin/env python3
"""LAMMPS holds a small granular packing; granet computes its moduli from LAMMPS's memory.

An FCC crystal of slightly polydisperse, slightly overlapping glass beads, shaken by a random
displacement, settles for a few thousand steps in LAMMPS (pair granular: hertz/material normal
law, tangential mindlin with Coulomb friction), which builds up tangential forces. granet then
takes positions, radii, box and `compute pair/local` contacts (with the tangential forces)
straight from LAMMPS, and computes the moduli. docs/lammps.md explains each step.

    PYTHONPATH=build/python /usr/bin/python3 examples/lammps/granular_moduli.py
    mpiexec -np 2 env PYTHONPATH=build/python /usr/bin/python3 examples/lammps/granular_moduli.py
"""
import argparse

import numpy as np
from lammps import lammps

import granet
from granet.lammps import packing_from_lammps

# Glass, SI units; granet's Hertz-Mindlin law and LAMMPS's hertz/material + mindlin agree for them.
E, NU, MU, DENSITY = 70e9, 0.3, 0.3, 2500.0
DIAMETER = 1e-3


def settle(lmp, cells=3, seed=1, steps=5000, gamma=0.5, jitter=5e-5):
    """Builds the packing in `lmp` and runs it for `steps` steps of 50 ns: grains displaced by
    up to `jitter` x D, damped by a drag `gamma` [kg/s] (the rotations are not damped, so the
    state is close to, not at, equilibrium; granet's checks say how close)."""
    spacing = np.sqrt(2.0) * DIAMETER * 0.999  # nearest neighbours 0.1 % closer than D
    lmp.commands_string(f"""
        units si
        atom_style sphere
        boundary p p p
        comm_modify vel yes
        lattice fcc {spacing!r}
        region box block 0 {cells} 0 {cells} 0 {cells}
        create_box 1 box
        create_atoms 1 box
        variable d atom {DIAMETER!r}*(1.0+0.002*(random(0.0,1.0,{seed})-0.5))
        set type 1 diameter v_d
        set type 1 density {DENSITY!r}
        displace_atoms all random {jitter * DIAMETER!r} {jitter * DIAMETER!r} {jitter * DIAMETER!r} {seed + 1} units box
        pair_style granular
        pair_coeff * * hertz/material {E!r} 0.2 {NU!r} tangential mindlin NULL 1.0 {MU!r}
        fix move all nve/sphere
        fix calm all viscous {gamma!r}
        timestep 5e-8
        compute stress all pressure NULL virial
        thermo_style custom step c_stress[1] c_stress[2] c_stress[3]
        thermo {steps}
        run {steps}
    """)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cells", type=int, default=3, help="FCC cells per side (4 grains each)")
    parser.add_argument("--steps", type=int, default=5000)
    parser.add_argument("--dump", help="also write the state as a LAMMPS dump (every digit), for `granet moduli`")
    parser.add_argument("--restart", help="also write a LAMMPS restart file of the state")
    args = parser.parse_args()
    lmp = lammps(cmdargs=["-log", "none", "-screen", "none", "-nocite"])
    try:
        settle(lmp, args.cells, steps=args.steps)
        packing = packing_from_lammps(lmp, E=E, nu=NU, mu=MU)
        if args.dump:
            lmp.command(f"write_dump all custom {args.dump} id type x y z radius vx vy vz omegax omegay omegaz "
                        "modify format float %.17g")
        if args.restart:
            lmp.command(f"write_restart {args.restart}")
    finally:
        lmp.close()
    result = granet.moduli(packing)
    if granet.mpi_rank() == 0:
        np.set_printoptions(precision=4, linewidth=120)
        print(f"{len(packing)} grains, {len(packing.contacts)} contacts from LAMMPS, P = {result['state']['P']:.4g} Pa")
        print("C [Pa] (Voigt 11 22 33 23 31 12):")
        print(result["C"])
        print(f"B = {result['B']:.4g} Pa, solver {result['solver']['name']} on {result['solver']['ranks']} rank(s)")


if __name__ == "__main__":
    main()
