// Mitsuba 0.6's guard against reflectances that create energy: a BSDF parameter whose largest
// value exceeds its physical bound (1 for an albedo, a reflectance factor or an opacity) is
// scaled down to 0.99 * bound / maximum of itself, with a warning at the parameter. Every BSDF
// accepts the boolean `ensureEnergyConservation` (default true); false keeps the values as given.
#pragma once
#include "core/properties.h"
#include "core/texture/texture.h"
#include <string>

namespace lp {

// Reads (and so accepts) the boolean `ensureEnergyConservation`, default true. BSDFs with no
// bounded parameter call it too, so the key is never reported as unused.
bool readEnsureEnergyConservation(const Properties& props);

// `texture` (the value of parameter `key`) unchanged when it stays within `bound` or the check is
// disabled; otherwise a copy scaled by 0.99 * bound / texture->maximum(), after a warning at the
// key's location (an error under -w).
TexturePtr ensureEnergyConservation(const Properties& props, const std::string& key, const TexturePtr& texture,
                                    float bound = 1.f);

// A texture times a constant factor (what ensureEnergyConservation returns when it scales).
class ScaledTexture final : public Texture {
 public:
  ScaledTexture(TexturePtr nested, float factor) : nested_(std::move(nested)), factor_(factor) {}
  Spectrum eval(const SurfaceInteraction& si) const override { return nested_->eval(si) * factor_; }
  float evalFloat(const SurfaceInteraction& si) const override { return nested_->evalFloat(si) * factor_; }
  Spectrum mean() const override { return nested_->mean() * factor_; }
  bool isConstant() const override { return nested_->isConstant(); }
  float maximum() const override { return nested_->maximum() * factor_; }
  std::string toString() const override;
  float factor() const { return factor_; }

 private:
  TexturePtr nested_;
  float factor_;
};

}  // namespace lp
