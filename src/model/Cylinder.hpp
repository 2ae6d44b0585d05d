#pragma once
// The wet part of a circular cylinder cut by a horizontal water plane, in closed form: what
// Rods (every slice) and Lines (every node's half segments) carry of buoyancy, added mass and
// drag where they pierce the surface.

namespace moorfarm::model {

/// The wet part of the slice [a, b] (arc length from end A) of a cylinder of radius R under a
/// horizontal water plane: its volume and first moments about end A, along the axis and along
/// u, the unit vector across the axis that points most upwards. The slice is cut into the disks
/// across its axis; each is wet below a chord, so the integrals are closed-form (exact for any
/// tilt, a level rod half under water included). Archimedes: the water's pressure on the wet
/// surface is rho g volume upwards through the wet volume's centroid.
struct WetPart {
  double volume = 0.0, axial = 0.0, lateral = 0.0;  // m^3, m^4, m^4
};

/// zA: end A's height above the water plane; qz: the axis' (A to B) vertical component,
/// sin_tilt = sqrt(1 - qz^2) its tilt from vertical.
WetPart wetPart(double a, double b, double zA, double qz, double sin_tilt, double R);

/// The wet fraction of the volume of a cylinder of radius R and length l whose axis starts at
/// height zA above the water plane and runs along a unit direction of vertical component qz.
double wetFraction(double l, double zA, double qz, double R);

}  // namespace moorfarm::model
