mod reference_hydrostatics;
