// Aerodynamic coefficient models of bluff objects in the rotorwash: the
// Newtonian-flow model of the reference design (c_l = K1 sin^2 a cos a,
// c_d = K2 sin^3 a) blended with small-angle data (zero-incidence drag cd0 and
// the slender-body normal-force slope) across the full range of incidence,
// a separated-flow suction term for flat sharp-edged faces in grazing and
// leeward flow (roof suction, which the Newtonian model lacks: a face in its
// shadow feels nothing), and a tabulated c_l / c_d / c_m option as a function
// of angle of attack and sideslip. Pure functions and plain data; thread safe.
//
// Conventions. A coefficient set is referred to the dynamic pressure
// q = 0.5 rho |V|^2 of the relative wind V (air velocity minus body velocity,
// m/s) and to a reference area (m^2): drag acts along V, lift perpendicular to
// V (see each function for its direction), the moment coefficient c_m is
// additionally referred to a reference length (m).
#ifndef RW_CORE_AERO_COEFFICIENTS_H_
#define RW_CORE_AERO_COEFFICIENTS_H_

#include <numbers>
#include <vector>

#include "rw/core/status.h"

namespace rw::core {

// Dimensionless lift, drag and moment coefficients of one surface or body.
struct AeroCoefficients {
  double cl = 0.0;  // Lift coefficient (perpendicular to the relative wind).
  double cd = 0.0;  // Drag coefficient (along the relative wind).
  double cm = 0.0;  // Pitching moment coefficient (tabulated model only; 0 otherwise).
};

// Parameters of the blended Newtonian-flow model, with defaults.
struct NewtonianBlendModel {
  // Newtonian lift factor K1 (c_l = K1 sin^2 a cos a); 2 for ideal Newtonian
  // flow (PHYSICS.md, "Bluff bodies").
  double k1 = 2.0;
  // Newtonian drag factor K2 (c_d = K2 sin^3 a); 2 for ideal Newtonian flow.
  double k2 = 2.0;
  // Drag coefficient at zero incidence (skin friction of a surface that is
  // parallel to the flow); it fades as cd0 cos^2 a.
  double cd0 = 0.01;
  // Small-angle normal-force slope (per rad): slender-body theory gives
  // dc_N/da = 2 (Munk, R. T. Jones), c_N = slope sin a cos a.
  double slender_lift_slope = 2.0;
  // Incidence (rad) below which the small-angle model alone applies.
  double blend_start_rad = 15.0 * std::numbers::pi / 180.0;
  // Incidence (rad) above which the Newtonian model alone applies (Newtonian
  // flow is valid above about 60 deg, PHYSICS.md).
  double blend_end_rad = 60.0 * std::numbers::pi / 180.0;
  // Separated-flow pressure coefficient (dimensionless, <= 0) of a flat,
  // sharp-edged face in grazing flow (incidence 0): the flow separates at the
  // face's leading edge and the separation bubble over it is at suction.
  // Surface-mounted cubes and low buildings in boundary-layer flow have roof
  // pressure coefficients of about -0.5 to -1 (Castro & Robins 1977, J. Fluid
  // Mech. 79; Hoerner, Fluid-Dynamic Lift); -0.6 stands for a roof-area
  // mean, at the mild end of that range (leading-edge peaks are stronger).
  // Newtonian flow has no term for it (a face in its shadow feels nothing).
  double cp_separated = -0.6;
  // Pressure coefficient (dimensionless, <= 0) of a face in the wake of the
  // body (incidence -90 deg, the base). 0 by default because K2 = 2 already
  // exceeds the measured total drag of a flat-faced bluff body (square flat
  // plate 1.17, PHYSICS.md; a cube about 1.05, Hoerner), i.e. the base
  // suction is already inside K2; adding it would count it twice.
  double cp_base = 0.0;
  // Windward incidence (rad) at which the separated-flow suction has faded
  // to 0. Roofs pitched into the wind change from suction to pressure at
  // pitches of roughly 15 to 30 deg (EN 1991-1-4, duopitch roof external
  // pressure tables); an isolated inclined plate's pressure side is
  // attached and positive within a few degrees (slender-body / thin-aerofoil
  // c_N = 2 sin a cos a). 15 deg, the start of the Newtonian blend, sits at
  // that crossover.
  double suction_fade_rad = 15.0 * std::numbers::pi / 180.0;
};

// Returns OK if every parameter of model is finite and in range
// (k1, k2, cd0, slope >= 0; 0 <= blend_start < blend_end <= pi/2;
// -3 <= cp_separated, cp_base <= 0; 0 < suction_fade <= pi/2); otherwise an
// error naming the field.
Status ValidateNewtonianBlend(const NewtonianBlendModel& model);

// Returns the weight (0..1) of the Newtonian model at incidence iota (rad,
// 0..pi/2): 0 below blend_start, 1 above blend_end, a C1 smoothstep between.
double NewtonianBlendWeight(const NewtonianBlendModel& model, double iota_rad);

// Returns the coefficients of a thin two-sided flat plate at angle of attack
// alpha (rad, any value; the angle from the plate's plane to the relative
// wind, positive when the wind blows onto the plate's "lower" side). With
// s = sin a, c = cos a and Newtonian weight w at incidence asin|s|:
//   c_l = (1 - w) slope s c + w K1 s |s| c,
//   c_d = cd0 c^2 + (1 - w) slope s^2 |c| + w K2 |s|^3.
// Lift is positive towards the plate's "upper" side resolved perpendicular to
// the wind. c_l is odd in alpha, c_d even; both are pi-periodic in the sense
// of a symmetric plate. REQUIRES: a valid model.
AeroCoefficients PlateCoefficients(const NewtonianBlendModel& model, double alpha_rad);

// Returns the coefficients of one face (panel) of a closed body at incidence
// iota (rad, -pi/2..pi/2): iota = asin(-n . V/|V|) for the face's outward unit
// normal n, positive when the face is windward. A windward face takes
// PlateCoefficients(iota) (lift pushes into the face); a leeward face is in
// the Newtonian shadow and only feels skin friction, c_d = cd0 cos^2 iota,
// so the coefficients are continuous as a face turns through grazing flow.
// REQUIRES: a valid model.
AeroCoefficients FacePanelCoefficients(const NewtonianBlendModel& model, double iota_rad);

// Returns the separated-flow pressure coefficient (dimensionless, <= 0) of a
// flat sharp-edged face at incidence iota (rad, -pi/2..pi/2, positive when
// windward, as in FacePanelCoefficients):
//   iota <= 0 (leeward):  Cp = cp_separated cos^2 iota + cp_base sin^2 iota,
//   0 < iota < fade:      Cp = cp_separated (1 - smoothstep(iota / fade)),
//   iota >= fade:         Cp = 0 (the Newtonian model alone).
// Continuous in iota, and 0 wherever Newtonian flow is valid (above 60 deg)
// as long as suction_fade <= blend_end. REQUIRES: a valid model.
double SeparatedPressureCoefficient(const NewtonianBlendModel& model, double iota_rad);

// Returns the coefficients of a flat, sharp-edged face (a box face, a
// cylinder's end cap): FacePanelCoefficients plus the separated-flow
// pressure Cp = SeparatedPressureCoefficient(iota) acting on the face
// normal. The pressure force -Cp q A n (n outward) resolves as
//   c_d += Cp sin iota,   c_l += Cp cos iota,
// with c_l along the lift direction of FacePanelCoefficients (into the face),
// so suction (Cp < 0) pulls the face outward: a roof in a horizontal wind
// (iota = 0) gets the upward lift -Cp q A. REQUIRES: a valid model.
AeroCoefficients SharpEdgedFaceCoefficients(const NewtonianBlendModel& model, double iota_rad);

// Returns the cross-flow coefficients of a long circular cylinder (a cable
// segment) whose axis makes the angle phi (rad) with the relative wind, based
// on diameter x length: the Newtonian pressure K cos^2 integrated over the
// windward half of the circumference gives a normal-force coefficient
// (2/3) K sin^2 phi, resolved as c_d = (2/3) K2 sin^3 phi and c_l = (2/3) K1
// sin^2 phi cos phi (lift perpendicular to the wind in the plane of wind and
// axis, towards the cylinder normal component of the wind); the axial skin
// friction cd0 cos^2 phi along the axis adds cd0 |cos phi|^3 to c_d and
// -cd0 cos^2 phi sin phi to c_l. REQUIRES: a valid model.
AeroCoefficients CrossFlowCylinderCoefficients(const NewtonianBlendModel& model, double phi_rad);

// A table of coefficients on a regular alpha x beta grid.
//
// The body-axis convention of the tabulated model: with the relative wind
// direction d in body axes written d = (cos b cos a, sin b, cos b sin a),
// alpha a = atan2(d_z, d_x) in (-pi, pi] and sideslip b = asin(d_y) in
// [-pi/2, pi/2]. Drag acts along d, lift along d x y_body (normalized), and c_m
// is a moment about the body y axis (right-handed), referred to q, the
// reference area and a reference length.
struct AeroTable {
  // Grid angles of attack (rad), strictly increasing, from -pi to pi.
  std::vector<double> alpha_rad;
  // Grid sideslip angles (rad), strictly increasing, from -pi/2 to pi/2, or a
  // single value when the coefficients do not depend on sideslip.
  std::vector<double> beta_rad;
  // Coefficients at grid node (i, j), stored at index i * beta_rad.size() + j.
  std::vector<double> cl;
  std::vector<double> cd;
  std::vector<double> cm;
};

// Returns OK if table is a complete finite grid covering the full range
// (see AeroTable); otherwise an error saying what is wrong.
Status ValidateAeroTable(const AeroTable& table);

// Returns the bilinear interpolation of table at alpha (rad; any value, taken
// modulo 2 pi into [-pi, pi]) and beta (rad, REQUIRES: -pi/2 <= beta <= pi/2).
// REQUIRES: a valid table.
AeroCoefficients InterpolateAeroTable(const AeroTable& table, double alpha_rad, double beta_rad);

}  // namespace rw::core

#endif  // RW_CORE_AERO_COEFFICIENTS_H_
