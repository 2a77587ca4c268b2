// Spatially varying parameters. Every colour or scalar parameter of a BSDF can be a texture.
#pragma once
#include "core/geometry/interaction.h"
#include "core/math/vec.h"
#include "core/object.h"
#include "core/properties.h"
#include <memory>

namespace lp {

class Texture : public Object {
 public:
  ObjectKind kind() const override { return ObjectKind::Texture; }
  virtual Spectrum eval(const SurfaceInteraction& si) const = 0;
  // Scalar use (roughness, opacity, bump height): the first channel for greyscale data,
  // otherwise the mean of the three channels.
  virtual float evalFloat(const SurfaceInteraction& si) const {
    const Spectrum s = eval(si);
    return (s.x + s.y + s.z) / 3.f;
  }
  // Average over the texture's domain: for light power estimates and albedo-based lobe choice.
  virtual Spectrum mean() const = 0;
  virtual bool isConstant() const { return false; }
  // Largest value of any channel (for validation such as "reflectance must be <= 1").
  virtual float maximum() const = 0;
};

using TexturePtr = std::shared_ptr<const Texture>;

class ConstantTexture final : public Texture {
 public:
  explicit ConstantTexture(const Spectrum& value) : value_(value) {}
  Spectrum eval(const SurfaceInteraction&) const override { return value_; }
  float evalFloat(const SurfaceInteraction&) const override { return value_.x == value_.y && value_.y == value_.z ? value_.x : (value_.x + value_.y + value_.z) / 3.f; }
  Spectrum mean() const override { return value_; }
  bool isConstant() const override { return true; }
  float maximum() const override { return maxComponent(value_); }
  std::string toString() const override;

 private:
  Spectrum value_;
};

// A colour parameter that may be given as a value (<rgb>, <spectrum>, <float>) or as a nested
// <texture name="...">. Marks the key read.
TexturePtr getTexture(const Properties& props, const std::string& name, const Spectrum& def);
TexturePtr getTexture(const Properties& props, const std::string& name, float def);
// Same, but the parameter must be present.
TexturePtr getTexture(const Properties& props, const std::string& name);

}  // namespace lp
