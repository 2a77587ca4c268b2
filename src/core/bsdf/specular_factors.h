// The specular reflection and transmission factors every smooth dielectric-like BSDF reads
// (dielectric, thindielectric), each kept below 1 on its own as Mitsuba 0.6 does, and whether
// each lobe can contribute at all (a constant zero factor removes the lobe from the flags).
#pragma once
#include "core/bsdf/energy.h"
#include "core/texture/texture.h"

namespace lp {

struct SpecularFactors {
  TexturePtr reflectance, transmittance;
  bool reflects = true, transmits = true;
};

inline SpecularFactors readSpecularFactors(const Properties& props) {
  SpecularFactors f;
  f.reflectance = ensureEnergyConservation(props, "specularReflectance", getTexture(props, "specularReflectance", 1.f));
  f.transmittance =
      ensureEnergyConservation(props, "specularTransmittance", getTexture(props, "specularTransmittance", 1.f));
  f.reflects = !(f.reflectance->isConstant() && f.reflectance->maximum() == 0.f);
  f.transmits = !(f.transmittance->isConstant() && f.transmittance->maximum() == 0.f);
  return f;
}

}  // namespace lp
