// Microfacet normal distributions (Beckmann, GGX, Phong) for the rough BSDFs, in the local
// shading frame (macro-normal +z, alphaU along +x, alphaV along +y).
//
// Sources:
//  [W07] Walter, Marschner, Li, Torrance, "Microfacet Models for Refraction through Rough
//        Surfaces", EGSR 2007: D (eqs. 28, 30, 33), Smith G1 (eqs. 23, 25, 34), Phong-Beckmann
//        equivalence alpha_p = 2 / alpha_b^2 - 2 (sec. 5.2).
//  [H14] Heitz, "Understanding the Masking-Shadowing Function in Microfacet-Based BRDFs",
//        JCGT 3(2), 2014: anisotropic D (eqs. 84, 85), Lambda with the projected roughness
//        alpha_o = sqrt(cos^2 phi alphaU^2 + sin^2 phi alphaV^2) (eqs. 80, 86, 87).
//  [HD14] Heitz, d'Eon, "Importance Sampling Microfacet-Based BSDFs using the Distribution of
//        Visible Normals", EGSR 2014: D_wi(m) = G1(wi, m) max(0, wi.m) D(m) / cos(theta_i)
//        (eq. 2), and sampling by stretching to alpha = 1, sampling slopes, unstretching (sec. 4).
//  [H18] Heitz, "Sampling the GGX Distribution of Visible Normals", JCGT 7(4), 2018: an exact
//        closed-form visible-normal sampler for GGX (used instead of [HD14]'s fitted inverse).
//  [AS00] Ashikhmin, Shirley, "An Anisotropic Phong BRDF Model", JGT 5(2), 2000: anisotropic
//        Phong exponent e(phi) = eU cos^2 phi + eV sin^2 phi.
#pragma once
#include "core/geometry/interaction.h"
#include "core/math/vec.h"
#include "core/properties.h"
#include "core/texture/texture.h"
#include <string>

namespace lp {

enum class MicrofacetType { Beckmann, GGX, Phong };
const char* microfacetTypeName(MicrofacetType type);

class MicrofacetDistribution {
 public:
  // Roughness below 1e-4 is raised to 1e-4 (as Mitsuba 0.6 does): the formulas divide by alpha.
  // Phong never samples visible normals (no closed-form visible-normal sampler); it falls back
  // to sampling D(m) cos(theta_m), as Mitsuba 0.6 does.
  MicrofacetDistribution(MicrofacetType type, float alphaU, float alphaV, bool sampleVisible = true);

  MicrofacetType type() const { return type_; }
  float alphaU() const { return alphaU_; }
  float alphaV() const { return alphaV_; }
  bool isIsotropic() const { return alphaU_ == alphaV_; }
  bool samplesVisible() const { return sampleVisible_; }
  // Multiplies both roughnesses (for roughdielectric's widened sampling lobe).
  MicrofacetDistribution scaled(float factor) const;

  // Normal distribution D(m) per unit solid angle of m; zero for m.z <= 0.
  // Normalised so that the integral of D(m) cos(theta_m) over the hemisphere is 1.
  float D(const Vec3& m) const;
  // Smith's masking function G1(v, m) [W07 eq. 23 with H14's anisotropic Lambda]: 0 when v sees
  // the back of the facet, i.e. (v.m) (v.z) <= 0.
  float G1(const Vec3& v, const Vec3& m) const;
  // Separable shadowing-masking G1(wi, m) G1(wo, m) [W07 eq. 23], as Mitsuba 0.6 uses.
  float G(const Vec3& wi, const Vec3& wo, const Vec3& m) const { return G1(wi, m) * G1(wo, m); }
  // Smith's Lambda(v) [H14 eq. 72]: G1 = 1 / (1 + Lambda) on the front side.
  float smithLambda(const Vec3& v) const;

  // The sampler the BSDFs use: visible normals from wi when enabled, else D(m) cos(theta_m).
  // wi may lie below the surface (roughdielectric); normals are sampled as seen from -wi then,
  // so the result always has m.z > 0. pdf() is the density of sample() per solid angle of m.
  Vec3 sample(const Vec3& wi, const Point2& u) const;
  float pdf(const Vec3& wi, const Vec3& m) const;

  // m with density D(m) cos(theta_m) [W07 eqs. 28, 35 and their anisotropic forms].
  Vec3 sampleAll(const Point2& u) const;
  float pdfAll(const Vec3& m) const { return D(m) * m.z; }
  // Visible normals from wi (wi.z > 0) [HD14, H18]; not for Phong.
  Vec3 sampleVisibleNormal(const Vec3& wi, const Point2& u) const;
  float pdfVisible(const Vec3& wi, const Vec3& m) const;

  std::string toString() const;

 private:
  // alpha_o tan(theta_v) with the projected roughness of [H14 eq. 80], i.e. 1 / a of [W07].
  float projectedRoughnessTan(const Vec3& v) const;
  // The exponent of the (anisotropic) Phong lobe in the azimuth of m [AS00].
  float phongExponent(const Vec3& m) const;

  MicrofacetType type_;
  float alphaU_, alphaV_;
  bool sampleVisible_;
  float exponentU_ = 0.f, exponentV_ = 0.f;  // Phong only
};

// The roughness parameters shared by roughconductor, roughdielectric and roughplastic, read
// from a plugin's Properties as Mitsuba 0.6 defines them:
//   distribution: "beckmann" (default), "ggx", "phong" (alias "as");
//   alpha (float or texture, 0.1); alphaU and alphaV (float or texture) each default to alpha;
//   sampleVisible (bool, true).
struct MicrofacetSettings {
  MicrofacetType type = MicrofacetType::Beckmann;
  TexturePtr alphaU, alphaV;  // the same pointer when isotropic
  bool sampleVisible = true;

  bool isotropic() const { return alphaU == alphaV; }
  bool isConstant() const { return alphaU->isConstant() && alphaV->isConstant(); }
  // The distribution at a surface point (textures evaluated at si).
  MicrofacetDistribution at(const SurfaceInteraction& si) const;
  std::string toString() const;
};

// Throws LoadError for an unknown distribution, negative roughness, or (allowAnisotropic = false)
// alphaU/alphaV at all.
MicrofacetSettings readMicrofacetSettings(const Properties& props, bool allowAnisotropic);

}  // namespace lp
