// Area-measure densities of the two random walks, for the MIS weights of core/bidir/mis.h.
// Conventions (Veach's thesis, sec. 10.2; for lights at infinity the split into a direction
// density at y_0 and a disk-position density at y_1 of PBRT 3rd ed., sec. 16.3.4):
//  - surfaces: BSDF solid-angle densities times |cos| / d^2 at the receiving vertex;
//  - the sensor (pinhole): position density 1, direction density from Sensor::pdfWe;
//  - emitters at a finite position: the origin density is the selection pmf times the
//    next-event (sampleDirect) density expressed per unit area, so that s = 0 and s = 1 are
//    weighed with the density s = 1 really uses; the emission direction from Emitter::pdfRay;
//  - emitters at infinity: the origin density is pmf times the solid-angle density of the
//    direction (Emitter::pdfDirect), the next vertex gets the disk density times |cos|.
#pragma once
#include "core/bidir/vertex.h"
#include "core/bsdf/bsdf.h"

namespace lp {

class Scene;

namespace bidir {

// Density (per area at `next`) with which a walk standing at `cur`, having arrived from `prev`
// (ignored for sensor and emitter vertices), chooses `next` with `cur`'s non-delta lobes.
// `mode` is the transport mode of that walk.
double pdfNext(const Scene& scene, const PathVertex* prev, const PathVertex& cur, const PathVertex& next,
               TransportMode mode);

// Density (per area at `next`, or as described above) of an emitted ray from `origin`, a point
// of emitter `e` (or at infinity for emitters at infinity), reaching `next`.
double pdfEmission(const Emitter& e, const PathVertex& origin, const PathVertex& next);

// Density with which the emitter walk starts at `origin` on emitter `e`, given that its next
// vertex is `next`: selection pmf times the origin density described above.
double pdfEmitterOrigin(const Scene& scene, const Emitter& e, const PathVertex& origin, const PathVertex& next);

}  // namespace bidir
}  // namespace lp
