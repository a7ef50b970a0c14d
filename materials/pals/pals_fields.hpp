#pragma once
// Names of the fields the Pals material keeps (Peridigm's names where it has them).
#include <string>

namespace kerf::pals_field {

inline const std::string weighted_volume = "Weighted_Volume";  // sum sigma |xi|^2 V (deviatoric influence)
inline const std::string dilatation = "Dilatation";
inline const std::string pressure = "Pals_Pressure";
// Six per point each, interleaved; written out as ..._1 .. ..._6 (pals_outputs.cpp).
inline const std::string dilatation_multipliers = "Lagrange_Multiplier_Dilatation";
inline const std::string deviatoric_multipliers = "Lagrange_Multiplier_Deviatoric";
inline const std::string dilatation_normalization = "Dilatation_Normalization";
inline const std::string deviatoric_normalization = "Deviatoric_Normalization";
// Sum of the point's bond damage when its multipliers were last computed.
inline const std::string damage_sum = "Pals_Multiplier_Damage";
inline const std::string energy = "Stored_Elastic_Energy";                  // J
inline const std::string energy_density = "Stored_Elastic_Energy_Density";  // J/m^3

}  // namespace kerf::pals_field
