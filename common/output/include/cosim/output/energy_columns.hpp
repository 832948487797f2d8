#pragma once
// The energy budget in the run file (docs/output.md "The energy budget"), J/m per 1 m depth: one /series dataset
// `energy` of shape n×10 whose columns the attribute /series@energy_columns names (comma-separated, in the order of
// ParticleEnergyRow). One dataset, not ten: every output step appends and flushes each /series dataset, and ten
// scalar datasets cost a written row 10 times the appends (and the flush their metadata). The potential energy is
// the contract's `potential_energy`; these add where the rest of the energy is and went.

#include "cosim/output/run_file.hpp"

namespace cosim::output {

/// The particles' budget (the DEM's, dem/energy_budget.hpp), J/m, in the dataset's column order.
struct ParticleEnergyRow {
  double kinetic_translational = 0.0;
  double kinetic_rotational = 0.0;
  double elastic = 0.0;             ///< stored in the contacts, eq. (1)
  double tangential_spring = 0.0;   ///< stored in the tangential springs, eq. (3)
  double normal_damping = 0.0;      ///< cumulative dissipation
  double tangential_damping = 0.0;  ///< cumulative dissipation
  double sliding = 0.0;             ///< cumulative dissipation
  double wall_work = 0.0;           ///< cumulative work of the tapping walls
  double contact_model_work = 0.0;  ///< cumulative energy created by the contact law
  double residual = 0.0;            ///< the imbalance
};

/// The fluid's columns of a coupled run, J/m, after the particles' (coupler/fluid_energy_ledger.hpp).
struct FluidEnergyRow {
  double fluid_load_work = 0.0;      ///< cumulative work of the fluid's loads on the particles (the DEM's)
  double fluid_kinetic = 0.0;        ///< ∫ ½ρ|u|² at the last fluid solve
  double viscous_dissipation = 0.0;  ///< cumulative ∫∫ 2μ D:D
  double fluid_gravity_work = 0.0;   ///< cumulative ∫∫ ρ g·u
};

/// The value of /series@energy_columns: the column names of /series/energy.
inline constexpr const char* kEnergyColumnNames =
    "kinetic_translational,kinetic_rotational,elastic,tangential_spring,normal_damping,tangential_damping,sliding,"
    "wall_work,contact_model_work,residual";
/// The same for a coupled run with a fluid: the particles' ten, then the fluid's four.
inline constexpr const char* kCoupledEnergyColumnNames =
    "kinetic_translational,kinetic_rotational,elastic,tangential_spring,normal_damping,tangential_damping,sliding,"
    "wall_work,contact_model_work,residual,fluid_load_work,fluid_kinetic,viscous_dissipation,fluid_gravity_work";

/// Registers /series/energy (before the first series row) and appends one row per series row.
class EnergyColumns {
 public:
  /// `with_fluid`: the 14 columns of kCoupledEnergyColumnNames, else the 10 of kEnergyColumnNames.
  explicit EnergyColumns(RunFile& file, bool with_fluid = false);
  /// @pre constructed without fluid
  void append(const ParticleEnergyRow& row);
  /// @pre constructed with fluid
  void append(const ParticleEnergyRow& row, const FluidEnergyRow& fluid);

 private:
  AppendableDataset* energy_;
  bool with_fluid_;
};

}  // namespace cosim::output
