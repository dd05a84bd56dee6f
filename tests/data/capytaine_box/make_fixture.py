"""Regenerate the Capytaine box-barge fixture (dev only; not run by the tests).

A rectangular barge, 10 m long, 4 m wide, 2 m draught, body origin on the calm
waterline above the centre of the bottom (WAMIT axes: x forward, y port, z up).
Radiation and diffraction are solved with Capytaine for a few frequencies including
the limits omega = 0 and omega = infinity, and the results are written in WAMIT
format with `capytaine.io.wamit.export_to_wamit` (length scale ULEN = 1).

    python -m venv /tmp/capyenv && /tmp/capyenv/bin/pip install capytaine
    /tmp/capyenv/bin/python tests/data/capytaine_box/make_fixture.py

The frequencies stay below the first irregular frequency of the box (about
3.0 rad/s: interior Dirichlet mode with k^2 = (pi/10)^2 + (pi/4)^2), so no lid is used.
"""

from pathlib import Path

import numpy as np
import xarray
import capytaine as cpt
from capytaine.io.wamit import export_to_wamit

HERE = Path(__file__).resolve().parent
RHO = 1025.0
G = 9.81
LENGTH, BEAM, DRAUGHT = 10.0, 4.0, 2.0
OMEGAS = [0.0, 0.4, 0.8, 1.2, 1.6, 2.0, 2.5, np.inf]
HEADINGS = np.radians([0.0, 45.0, 90.0, 135.0, 180.0])

mesh = cpt.mesh_parallelepiped(
    size=(LENGTH, BEAM, DRAUGHT),
    center=(0.0, 0.0, -DRAUGHT / 2),
    resolution=(20, 8, 4),
    missing_sides={"top"},
    name="box",
)
body = cpt.FloatingBody(
    mesh=mesh,
    dofs=cpt.rigid_body_dofs(rotation_center=(0.0, 0.0, 0.0)),
    center_of_mass=(0.0, 0.0, -1.0),
    mass=RHO * LENGTH * BEAM * DRAUGHT,
    name="box",
)
body.hydrostatic_stiffness = body.compute_hydrostatic_stiffness(rho=RHO, g=G)

test_matrix = xarray.Dataset(
    coords={
        "omega": OMEGAS,
        "wave_direction": HEADINGS,
        "radiating_dof": list(body.dofs),
        "water_depth": [np.inf],
        "rho": [RHO],
        "g": [G],
    }
)
cpt.set_logging("ERROR")
solver = cpt.BEMSolver()
dataset = solver.fill_dataset(test_matrix, body, n_jobs=1)

export_to_wamit(dataset, str(HERE / "box"), exports=("1", "3", "3fk", "3sc", "hst"))

print("capytaine", cpt.__version__, "panels", mesh.nb_faces)
for omega in OMEGAS:
    a33 = float(dataset["added_mass"].sel(omega=omega, influenced_dof="Heave", radiating_dof="Heave"))
    a35 = float(dataset["added_mass"].sel(omega=omega, influenced_dof="Heave", radiating_dof="Pitch"))
    a53 = float(dataset["added_mass"].sel(omega=omega, influenced_dof="Pitch", radiating_dof="Heave"))
    b33 = float(dataset["radiation_damping"].sel(omega=omega, influenced_dof="Heave", radiating_dof="Heave"))
    print(f"omega {omega:6.3f}  a33 {a33:.6e} kg  a35 {a35:.6e}  a53 {a53:.6e}  b33 {b33:.6e} kg/s")
print("hydrostatic stiffness (N/m, N, N m):")
print(np.array(body.hydrostatic_stiffness))
x = dataset["excitation_force"].sel(omega=1.2, wave_direction=np.pi, influenced_dof="Heave").item()
print("X3(omega=1.2, beta=180 deg), Capytaine e^{-i omega t}:", x)
