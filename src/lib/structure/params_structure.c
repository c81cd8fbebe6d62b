/* Keys of the flexible track structures (ld_structure.h).  Defaults: the
 * ballasted track of Zhai et al. 2004 (JSV 270, 673-683) where that set
 * gives a value, as quoted in issue #15; values marked "assumed" have no
 * source here.  data/tracks/ballasted-*.ini and slab-*.ini give complete
 * sets with the source of each value. */
#include "ld_params.h"

#define NUM(key, unit, def, lo, hi, flags, doc) {key, LD_PARAM_NUM, unit, def, lo, hi, flags, NULL, doc}

const ld_param_def ld_params_structure[] = {
    {"structure.type", LD_PARAM_CHOICE, "-", "rigid", 0, 0, 0, "rigid|ballasted|slab",
     "track structure: rigid (the vehicle models' track, no structure), ballasted (seed 000 "
     "element) or slab (seed 002 element)"},
    NUM("structure.length", "m", "60", 1, 5000, 0,
        "length of the modelled track (sweep: of the moving window that travels with the car)"),
    {"structure.ends", LD_PARAM_CHOICE, "-", "semi-infinite", 0, 0, 0,
     "semi-infinite|free|clamped",
     "track ends: semi-infinite (static end stiffness of a semi-infinite beam on the "
     "equivalent Winkler foundation, with its damping), free, or clamped rails"},
    NUM("structure.support_spacing", "m", "0.6", 0.1, 5, 0,
        "sleeper or fastener spacing a (Zhai et al. 2004: 0.6 m)"),
    NUM("structure.elements_per_span", "-", "2", 1, 64, LD_PF_INT,
        "rail elements between two supports (even for slab track: slab joints at mid-span)"),
    NUM("structure.rail_E", "Pa", "2.059e11", 0, 1e13, LD_PF_GT_MIN, "rail Young's modulus (Zhai 2004)"),
    NUM("structure.rail_G", "Pa", "7.92e10", 0, 1e13, LD_PF_GT_MIN,
        "rail shear modulus (E/(2(1 + 0.3)))"),
    NUM("structure.rail_mass", "kg/m", "60.64", 0, 1e4, LD_PF_GT_MIN, "rail mass per length (Zhai 2004)"),
    NUM("structure.rail_area", "m^2", "7.745e-3", 0, 1, LD_PF_GT_MIN,
        "rail cross-section area (CHN60, 77.45 cm^2)"),
    NUM("structure.rail_Iv", "m^4", "3.217e-5", 0, 1, LD_PF_GT_MIN,
        "second moment of area for vertical bending (Zhai 2004)"),
    NUM("structure.rail_Il", "m^4", "5.24e-6", 0, 1, LD_PF_GT_MIN,
        "second moment of area for lateral bending (CHN60)"),
    NUM("structure.rail_J", "m^4", "2.47e-6", 0, 1, LD_PF_GT_MIN,
        "torsion constant (GJ = 1.9587e5 N m^2, Shock Vib. 2019 art. 2015465 Table 2)"),
    NUM("structure.rail_Ip", "m^4", "3.741e-5", 0, 1, LD_PF_GT_MIN,
        "polar moment of area for the torsional inertia (Iv + Il)"),
    NUM("structure.rail_head_height", "m", "0", 0, 1, 0,
        "contact mode (ld_wrc.h): height of the wheel-rail contact above the rail's torsion "
        "axis, so a rail roll theta moves the head by -h theta and a lateral force twists the "
        "rail (CHN60: about 0.13 m, 176 mm high, shear centre ~45 mm above the foot); 0 by "
        "default: the co-simulation exchanges this stiff, low-inertia coupling explicitly and in "
        "flange contact it is unstable (R 1500 m at 200 km/h leaves the table at 0.064 s with "
        "0.13 m and H = 1e-4 s; also chatters at 2.5e-5 s)"),
    NUM("structure.pad_kv", "N/m", "6.5e7", 0, 1e12, LD_PF_GT_MIN,
        "vertical pad/fastener stiffness per rail seat (Zhai 2004; seed 002: 6e7)"),
    NUM("structure.pad_cv", "N s/m", "7.5e4", 0, 1e9, 0, "vertical pad damping per rail seat (Zhai 2004)"),
    NUM("structure.pad_kl", "N/m", "1.5e7", 0, 1e12, LD_PF_GT_MIN,
        "lateral pad stiffness per rail seat (Shock Vib. 2019 Table 2)"),
    NUM("structure.pad_cl", "N s/m", "5e4", 0, 1e9, 0, "lateral pad damping per rail seat (Shock Vib. 2019 Table 2)"),
    NUM("structure.pad_kx", "N/m", "2e7", 0, 1e12, LD_PF_GT_MIN,
        "longitudinal restraint of the rail per seat (assumed)"),
    NUM("structure.pad_kt", "N m/rad", "1e5", 0, 1e12, LD_PF_GT_MIN,
        "torsional restraint of the rail per seat (assumed)"),
    NUM("structure.sleeper_mass", "kg", "237", 0, 1e5, LD_PF_GT_MIN, "mass of one sleeper (Zhai 2004)"),
    NUM("structure.sleeper_roll_inertia", "kg m^2", "133.5", 0, 1e6, LD_PF_GT_MIN,
        "sleeper roll inertia about its centre (uniform 2.6 m bar, assumed)"),
    NUM("structure.ballast_kv", "N/m", "4.953e7", 0, 1e12, LD_PF_GT_MIN,
        "vertical support per rail seat below the sleeper, ballast and subgrade in series "
        "(2.81e7 N/m with the pad, issue #15 for Zhai 2004)"),
    NUM("structure.ballast_cv", "N s/m", "5.88e4", 0, 1e9, 0,
        "vertical ballast damping per rail seat (Zhai 2004)"),
    NUM("structure.ballast_kl", "N/m", "5e7", 0, 1e12, LD_PF_GT_MIN,
        "lateral ballast stiffness per sleeper (assumed)"),
    NUM("structure.ballast_cl", "N s/m", "4e4", 0, 1e9, 0, "lateral ballast damping per sleeper (assumed)"),
    NUM("structure.slab_E", "Pa", "3.6e10", 0, 1e12, LD_PF_GT_MIN,
        "slab Young's modulus (Shock Vib. 2019 Table 2)"),
    NUM("structure.slab_nu", "-", "0.25", 0, 0.5, LD_PF_LT_MAX, "slab Poisson ratio (Shock Vib. 2019 Table 2)"),
    NUM("structure.slab_density", "kg/m^3", "2400", 0, 1e5, LD_PF_GT_MIN,
        "slab density (Shock Vib. 2019 Table 2)"),
    NUM("structure.slab_width", "m", "2.4", 0, 10, LD_PF_GT_MIN, "slab width (seed 002)"),
    NUM("structure.slab_thickness", "m", "0.19", 0, 2, LD_PF_GT_MIN, "slab thickness (seed 002)"),
    NUM("structure.fasteners_per_slab", "-", "8", 1, 100, LD_PF_INT,
        "fasteners on one slab: slab module = fasteners x spacing (seed 002: 4.93 m slab)"),
    NUM("structure.cam_E", "Pa", "3e8", 0, 1e11, LD_PF_GT_MIN, "CAM layer elastic modulus (seed 002)"),
    NUM("structure.cam_thickness", "m", "0.05", 0, 1, LD_PF_GT_MIN,
        "CAM layer thickness; vertical support cam_E/thickness per area (CRTS I, assumed)"),
    NUM("structure.cam_cv", "N s/m^3", "1.2e5", 0, 1e12, 0,
        "CAM vertical damping per area (9e4 N s/m per 0.625 x 1.2 m^2, Shock Vib. 2019 Table 2)"),
    NUM("structure.cam_kl", "N/m^3", "2.5e9", 0, 1e14, LD_PF_GT_MIN,
        "CAM lateral stiffness per area (shear modulus / thickness, assumed)"),
    NUM("structure.cam_cl", "N s/m^3", "1.2e5", 0, 1e12, 0, "CAM lateral damping per area (assumed)"),
    {NULL, 0, NULL, NULL, 0, 0, 0, NULL, NULL},
};
