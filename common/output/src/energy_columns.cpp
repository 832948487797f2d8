#include "cosim/output/energy_columns.hpp"

#include <array>
#include <cassert>

namespace cosim::output {
namespace {

constexpr std::size_t kParticleColumns = 10, kCoupledColumns = 14;

std::array<double, kCoupledColumns> values(const ParticleEnergyRow& p, const FluidEnergyRow& f) {
  return {p.kinetic_translational, p.kinetic_rotational, p.elastic,       p.tangential_spring,
          p.normal_damping,        p.tangential_damping, p.sliding,       p.wall_work,
          p.contact_model_work,    p.residual,           f.fluid_load_work, f.fluid_kinetic,
          f.viscous_dissipation,   f.fluid_gravity_work};
}

}  // namespace

EnergyColumns::EnergyColumns(RunFile& file, bool with_fluid)
    : energy_(&file.add_series_column("energy", ElementType::kFloat64,
                                      {with_fluid ? kCoupledColumns : kParticleColumns}, "J/m")),
      with_fluid_(with_fluid) {
  file.set_attribute("/series", "energy_columns", with_fluid ? kCoupledEnergyColumnNames : kEnergyColumnNames);
}

void EnergyColumns::append(const ParticleEnergyRow& p) {
  assert(!with_fluid_);
  const auto row = values(p, {});
  energy_->append(std::span<const double>(row.data(), kParticleColumns));
}

void EnergyColumns::append(const ParticleEnergyRow& p, const FluidEnergyRow& fluid) {
  assert(with_fluid_);
  const auto row = values(p, fluid);
  energy_->append(std::span<const double>(row));
}

}  // namespace cosim::output
