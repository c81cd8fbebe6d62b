/* Keys of the full-vehicle model (ld_vehicle.h) beyond the single-bogie ones
 * of params_bogie.c, which keep their meaning (same names where linbogie's
 * meaning matches).  Values: data/vehicles/hs-generic.ini; heights are above
 * the top of rail, longitudinal positions from the car-body centre. */
#include "ld_params.h"

#define V (LD_PF_VEHICLE | LD_PF_GT_MIN)
#define Z LD_PF_VEHICLE
#define END {NULL, 0, NULL, NULL, 0, 0, 0, NULL, NULL}

const ld_param_def ld_params_vehicle[] = {
    {"body.mass", LD_PARAM_NUM, "kg", NULL, 0, 1e6, V, NULL, "car-body mass"},
    {"body.roll_inertia", LD_PARAM_NUM, "kg m^2", NULL, 0, 1e8, V, NULL,
     "car-body roll moment of inertia about its centre of gravity"},
    {"body.pitch_inertia", LD_PARAM_NUM, "kg m^2", NULL, 0, 1e9, V, NULL,
     "car-body pitch moment of inertia"},
    {"body.yaw_inertia", LD_PARAM_NUM, "kg m^2", NULL, 0, 1e9, V, NULL,
     "car-body yaw moment of inertia"},
    {"body.cg_height", LD_PARAM_NUM, "m", NULL, 0, 5, V, NULL,
     "car-body centre of gravity above the top of rail"},
    {"body.floor_height", LD_PARAM_NUM, "m", NULL, 0, 5, V, NULL,
     "height of the floor accelerometers (body1_ay, body2_ay) above the top of rail"},
    {"body.half_bogie_distance", LD_PARAM_NUM, "m", NULL, 0, 50, V, NULL,
     "half the distance between the bogie centres"},
    {"body.torsion_stiffness", LD_PARAM_NUM, "N m/rad", "8.5e7", 0, 1e13, LD_PF_GT_MIN,
     NULL,
     "torsional stiffness between the front and rear halves of the car body (each carries half "
     "the body's mass and roll inertia; the secondary suspension of bogie 1 acts on the front "
     "half, that of bogie 2 on the rear one).  The default puts the free twist mode, "
     "sqrt(4 k / body.roll_inertia), at 12 Hz for the default vehicle, in the range of the first "
     "torsion modes of high-speed car bodies (see README); 1e12 behaves as a rigid body"},
    {"wheelset.roll_inertia", LD_PARAM_NUM, "kg m^2", "-1", -1, 1e5, 0, NULL,
     "wheelset roll moment of inertia, only where the wheelset's bounce and roll are states "
     "(structure.coupling = contact, ld_vehicle_flex.h; on rigid track roll follows the contact "
     "table); -1: wheelset.yaw_inertia (assumed: roll and yaw inertias are equal but for the "
     "axle's small polar share)"},
    {"wheelset.spin_inertia", LD_PARAM_NUM, "kg m^2", "100", 0, 1e5, 0, NULL,
     "wheelset polar moment of inertia about the axle, for the gyroscopic moments of the "
     "spinning wheelset (roll from yaw rate, yaw from roll rate; 0 removes them); estimate for an 860 mm "
     "wheelset with brake discs (two 350 kg wheels ~ 78, three 120 kg discs ~ 18, axle ~ 2)"},
    {"contact.spin", LD_PARAM_NUM, "-", "0", 0, 1, LD_PF_INT, NULL,
     "1: the spin creepage of each contact (its contact angle and the wheelset's yaw rate in "
     "space) adds its lateral creep force, Kalker's -f23 phi for small creepage with Polach's "
     "(1999) saturation (ld_creep_polach_spin); 0 (default): neglected.  Off by default: the "
     "centred wheelset's spin creepage from its conicity partly saturates Polach's spin force, "
     "so with it the straight-running critical speed depends on contact.friction (README)"},
    {"contact.load_sharing", LD_PARAM_NUM, "-", "0", 0, 1, LD_PF_INT, NULL,
     "1: where a wheel has a second contact point within 2 mm of vertical gap "
     "(the flange before it touches, the lifted tread after), both points carry load by "
     "their compatibility: each point's Hertz approach is the wheel's approach minus the "
     "point's gap, N = (approach cos(delta) / d1)^1.5, so the load moves continuously between "
     "tread and flange; 0 (default, for now: see README): only the table's main (rigid) "
     "contact point carries load"},
    {"bogie.roll_inertia", LD_PARAM_NUM, "kg m^2", NULL, 0, 1e6, V, NULL,
     "bogie frame roll moment of inertia"},
    {"bogie.pitch_inertia", LD_PARAM_NUM, "kg m^2", NULL, 0, 1e6, V, NULL,
     "bogie frame pitch moment of inertia"},
    {"bogie.cg_height", LD_PARAM_NUM, "m", NULL, 0, 3, V, NULL,
     "bogie frame centre of gravity above the top of rail"},
    {"primary.kz", LD_PARAM_NUM, "N/m", NULL, 0, 1e10, V, NULL,
     "primary vertical stiffness per axle box"},
    {"primary.cz", LD_PARAM_NUM, "N s/m", NULL, 0, 1e8, Z, NULL,
     "primary vertical damping per axle box"},
    {"secondary.kz", LD_PARAM_NUM, "N/m", NULL, 0, 1e10, V, NULL,
     "secondary vertical stiffness per side (air spring)"},
    {"secondary.cz", LD_PARAM_NUM, "N s/m", NULL, 0, 1e8, Z, NULL,
     "secondary vertical damping per side"},
    {"secondary.height", LD_PARAM_NUM, "m", NULL, 0, 3, V, NULL,
     "height above the top of rail at which every secondary element (air springs, dampers, "
     "yaw dampers, bump stops) acts"},
    {"secondary.roll_stiffness", LD_PARAM_NUM, "N m/rad", NULL, 0, 1e9, Z, NULL,
     "anti-roll bar stiffness per bogie (body roll relative to the bogie frame)"},
    {"secondary.bump_clearance", LD_PARAM_NUM, "m", NULL, 0, 0.5, Z, NULL,
     "lateral bump-stop clearance between car body and bogie frame (free play each way)"},
    {"secondary.bump_k", LD_PARAM_NUM, "N/m", NULL, 0, 1e10, Z, NULL,
     "lateral bump-stop stiffness per bogie beyond the clearance"},
    {"track.rail_ky", LD_PARAM_NUM, "N/m", "4e7", 0, 1e11, LD_PF_GT_MIN, NULL,
     "lateral stiffness of each rail (massless rail head on a spring), which keeps flange "
     "forces finite; generic value of the order of measured rail lateral stiffness 20-60 MN/m"},
    {"track.rail_cy", LD_PARAM_NUM, "N s/m", "1e6", 0, 1e9, LD_PF_GT_MIN, NULL,
     "lateral damping of each rail, in parallel with track.rail_ky; generic, at the upper end "
     "of lateral track damping (several sleepers share a wheel's load): the flange's stiffness "
     "over this damper sets the explicit step in flange contact (2e5 is 3x slower there); "
     "steady curving does not depend on it"},
    {"integrator.method", LD_PARAM_CHOICE, "-", "rkf45", 0, 0, 0, "rkf45|rkck|rk8pd|rk4|msbdf",
     "GSL odeiv2 stepper: rkf45, rkck, rk8pd adaptive explicit; rk4 fixed step "
     "integrator.h; msbdf implicit (BDF, finite-difference Jacobian)"},
    {"integrator.rtol", LD_PARAM_NUM, "-", "1e-4", 0, 1, LD_PF_GT_MIN, NULL,
     "relative error tolerance per step of the adaptive methods"},
    {"integrator.atol", LD_PARAM_NUM, "-", "1e-7", 0, 1, LD_PF_GT_MIN, NULL,
     "absolute error tolerance per step (states in m, rad, m/s, rad/s)"},
    {"integrator.atol_rates", LD_PARAM_NUM, "-", "0", 0, 1, 0, NULL,
     "absolute error tolerance per step of the velocity states (m/s, rad/s) of the adaptive "
     "explicit methods, one vehicle (a train uses integrator.atol); 0 = integrator.atol"},
    {"integrator.h", LD_PARAM_NUM, "s", "1e-3", 0, 1, LD_PF_GT_MIN, NULL,
     "step of rk4; first trial step of the adaptive methods"},
    {"integrator.hmax", LD_PARAM_NUM, "s", "0.02", 0, 1, LD_PF_GT_MIN, NULL,
     "largest step the adaptive methods may take"},
    {"output.rate_hz", LD_PARAM_NUM, "Hz", "200", 0, 1e5, LD_PF_GT_MIN, NULL,
     "output samples per second of simulate's time history"},
    {"run.duration", LD_PARAM_NUM, "s", "0", 0, 1e6, 0, NULL,
     "simulated time; 0 = until the trailing axle leaves the end of the track (track.length)"},
    END,
};
