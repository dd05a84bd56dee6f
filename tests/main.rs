mod cli;
mod reference_hydrostatics;
