#!/usr/bin/env python3
"""Writes predgait's Coelophysis bauri model and its source table.

    python3 models/tools/make_coelophysis.py [--fit-table FILE] [--report]

from the repository root writes models/coelophysis/coelophysis.urdf and
docs/models/coelophysis.md. The model reconstructs the Coelophysis of Bishop,
Falisse, De Groote & Hutchinson 2021 (Sci Adv; the study's own model file is
not reachable): its topology, body mass and actuator set follow the study,
its bone lengths Persons & Currie 2016, its body proportions Henderson 2018,
and the rest is scaled from predgait's tinamou (models/tools/make_tinamou.py)
by isometry (Alexander & Jayes 1983) or reconstructed here. Every number
carries the key of its source or says how it was derived. Edit this script,
not the generated files.

--fit-table FILE  the text output of `predgait fit-muscles` for the model; it
                  becomes the "Fit quality" section of the docs (without it
                  the section already in the docs is kept).
--report          prints the geometry check of the muscle paths instead of
                  writing files.

The tail is a chain of caudal-vertebra links welded by fixed joints; only the
proximal and the distal tail joints move (predgait merges welded links into
one rigid body, so the chain costs nothing at solve time, and model edits can
move a tail joint to another vertebra).
"""
import math
import os
import random
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import make_tinamou as T  # noqa: E402
import skeleton  # noqa: E402  (the source the isometric scaling starts from)
from make_tinamou import inertia_attrs, md_table, sided_inertia  # noqa: E402
from vec3 import add, f, matmul, matvec, mirror, mirror_axis, rot, scale, sub, v3  # noqa: E402

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
URDF_PATH = os.path.join(ROOT, "models", "coelophysis", "coelophysis.urdf")
DOC_PATH = os.path.join(ROOT, "docs", "models", "coelophysis.md")

SOURCES = {
    "SA": "Bishop PJ, Falisse A, De Groote F, Hutchinson JR (2021) Predictive simulations of running gait reveal a "
          "critical dynamic role for the tail in bipedal dinosaur locomotion. Sci Adv 7:eabi7348, as restated in "
          "../shared/studies/coelophysis.md (body mass 13.1 kg; mid-stance hip height 0.45 m; 25 free DOF; thorax "
          "and trunk split at the first intervertebral joint cranial to the pubes, back joint lateroflexion only; "
          "proximal tail joint between the last sacral and first caudal vertebra, distal tail joint at mid-length, "
          "each dorsiflexion and lateroflexion; neck and head one segment with 2 DOF; forelimbs locked tucked, "
          "under 0.5 % of body mass; 33 MTUs per leg, CFL from the tail base to the fourth trochanter, CFB from "
          "the caudal pelvis, two MTUs across the MTP; ideal torque motors on the 7 axial DOF and a reserve on "
          "each MTP; one large contact sphere in the middle of each digits segment; time constants, contact "
          "parameters and damping scaled from the tinamou by isometry)",
    "SAS": "the study's model file (its Data S2) as reported by someone who inspected it [S in the study notes]: "
           "66 muscles, 3 contact geometries, total mass 13.115 kg, knee range 0-144 deg, hip flexion up to 83 deg, "
           "ankle 0-119 deg (in that file's own zero positions)",
    "PC16": "Persons WS, Currie PJ (2016) An approach to scoring cursorial limb proportions in carnivorous "
            "dinosaurs and an attempt to account for allometry. Sci Rep 6:19828, Tables 1-2 (C. bauri AMNH 7223: "
            "femur 209 mm, tibia with astragalus and calcaneum 224 mm, metatarsal III 126 mm)",
    "H18": "Henderson DM (2018) A buoyancy, balance and stability challenge to the hypothesis of a semi-aquatic "
           "Spinosaurus. PeerJ 6:e5409, Table 2 (C. bauri volumetric model: length 2.52 m, mass 10.3 kg, axial "
           "body 7.77 kg, each leg 1.20 kg, each arm 0.041 kg; whole-body COM 27.2 % of the gleno-acetabular "
           "distance in front of the acetabulum)",
    "R09": "Rinehart LF, Lucas SG, Heckert AB, Spielmann JA, Celeskey MD (2009) The paleobiology of Coelophysis "
           "bauri from the Upper Triassic Apachean Whitaker quarry, New Mexico. NMMNHS Bull 45, as cited in the "
           "study notes [S] (about 41 caudal vertebrae)",
    "CH02": "Carrano MT, Hutchinson JR (2002) Pelvic and hindlimb musculature of Tyrannosaurus rex. J Morphol "
            "253:207-228, and Hutchinson 2001 (Zool J Linn Soc 131:123-168, 169-197): the theropod hindlimb "
            "muscle set and the avian homologies used to place the paths (via the tinamou's avian paths)",
    "PC11": "Persons WS, Currie PJ (2011) The tail of Tyrannosaurus: reassessing the size and locomotive "
            "importance of the M. caudofemoralis in non-avian theropods. Anat Rec 294:119-131 (the CFL's origin "
            "on the caudal vertebrae and haemal spines; in Allosaurus it ends between caudals 24 and 32 [S])",
    "AJ83": "Alexander RMcN, Jayes AS (1983) A dynamic similarity hypothesis for the gaits of quadrupedal "
            "mammals. J Zool 201:135-152 (dynamically similar motion: lengths scale with L, times with "
            "sqrt(L/g), masses with L^3)",
    "TIN": "predgait's tinamou model (docs/models/tinamou.md, models/tools/make_tinamou.py): the values scaled "
           "here by isometry",
    "P": "Falisse A et al. (2019) J R Soc Interface 16:20190402 and its code PredSim (torque-actuator "
         "excitation-activation time constant 0.035 s; the limit-torque form)",
    "R": "reconstructed here (assumption; the derivation is in the text); not a published Coelophysis "
         "measurement",
}

# ----------------------------------------------------------------- body
BODY_MASS = 13.1  # kg [SA]
G = T.G
TARGET_HIP_HEIGHT = 0.45  # m, the study's mid-stance hip height [SA]; the standing pose is set to it [R]
# Isometric length scale from the tinamou [AJ83]: masses scale with L^3.
S_L = (BODY_MASS / T.BODY_MASS) ** (1.0 / 3.0)

# Bone lengths, m [PC16] (AMNH 7223, the specimen whose leg length, 559 mm, gives a tinamou-like crouch,
# h / leg length ~ 0.8, at the study's 0.45 m hip height). Digits: digit III with claw, 0.8 x metatarsal III [R].
L_FEMUR = 0.209
L_TIBIA = 0.224
L_MT = 0.126
L_DIGITS = 0.8 * L_MT

# Standing posture, segment angles below the horizontal [R]: femur cranioventral 50 deg, metatarsus
# cranioventral 55 deg; the tibia's (caudoventral) angle is solved so that the standing hip height is
# TARGET_HIP_HEIGHT (see standing_height).
STAND_FEMUR = math.radians(50.0)
STAND_MT = math.radians(55.0)
HIP_HALF_WIDTH = 0.045  # m, half the distance between the acetabula [R] (narrow theropod pelvis)

# Legs: each leg 1.20 / 10.3 of body mass [H18], shared among the segments as in the tinamou [TIN]
# (thigh : shank : metatarsus : digits = 6.1 : 3.4 : 0.9 : 0.45); COM positions and radii of gyration as
# fractions of the segment length as in the tinamou [TIN].
LEG_FRACTION = 1.20 / 10.3
LIMB_SHARE = {k: v / sum(T.MASS_FRACTION.values()) for k, v in T.MASS_FRACTION.items()}
LIMB_NAMES = {"femur": "femur", "tibiotarsus": "tibia", "tarsometatarsus": "metatarsus", "digits": "digits"}

# Axial body [R]. Lengths: skull 0.22 m, neck 0.40 m (rising 35 deg cranially from the cervicodorsal
# junction), shoulder to acetabulum (gleno-acetabular distance) 0.55 m, tail 1.20 m from the last sacral
# vertebra, which lies 0.09 m caudal of the acetabulum: 2.46 m in all, against 2.52 m [H18].
L_SKULL, L_NECK, NECK_RISE = 0.22, 0.40, math.radians(35.0)
GA_DISTANCE = 0.55
L_TAIL = 1.20
N_CAUDALS = 41  # [R09]
TAIL_BASE = (-0.09, 0.065, 0.0)   # proximal tail joint in the trunk frame: last sacral / first caudal [SA, R]
BACK_JOINT = (0.08, 0.075, 0.0)   # first intervertebral joint cranial to the pubes, trunk frame [SA, R]
NECK_JOINT = (0.46, 0.035, 0.0)   # cervicodorsal junction, thorax frame [R]
# Tail cross-section: an ellipse whose semi-axes taper linearly from the base (0.055 m high, 0.040 m wide)
# to the tip, density 1000 kg/m^3 (muscle and bone, no air spaces) [R]: its volume gives each vertebra's mass.
TAIL_SEMI_AXES = (0.055, 0.040)
TAIL_DENSITY = 1000.0
# Head and neck 7 % of body mass [R] (Henderson's axial body is 75 % of his total; head and neck a tenth of
# that); of it the skull 35 %. The rest of the axial mass: trunk (pelvis, sacrum, caudal gut and the hip
# muscles outside the leg segments) 40 %, thorax (ribcage, viscera, lungs, the tucked forelimbs) 60 % [R].
HEAD_NECK_FRACTION = 0.07
SKULL_SHARE = 0.35
TRUNK_SHARE = 0.40
ARM_FRACTION = 0.041 / 10.3  # each forelimb [H18], part of the thorax [SA]
# Ellipsoid semi-axes (x, y, z) of the trunk and thorax bodies for their inertia, and their COMs [R].
TRUNK_SEMI = (0.13, 0.10, 0.07)
TRUNK_COM = (0.01, -0.01, 0.0)         # trunk frame: over the acetabula, pelvis and gut below the sacrum
THORAX_SEMI = (0.24, 0.12, 0.08)
THORAX_COM = (0.20, -0.06, 0.0)        # thorax frame: mid ribcage, belly below the column

# ----------------------------------------------------------------- ranges (rad)
DEG = math.pi / 180.0
RANGES = {
    "pelvis_tx": (-5.0, 5.0), "pelvis_ty": (0.15, 0.80), "pelvis_tz": (-0.5, 0.5),
    "pelvis_tilt": (-math.pi / 2, math.pi / 2), "pelvis_list": (-math.pi / 2, math.pi / 2),
    "pelvis_rotation": (-math.pi / 2, math.pi / 2),
    # femur from 110 deg below to 20 deg above the horizontal: 130 deg [R] ([SAS]: flexion up to 83 deg in the
    # file's own zero)
    "hip_flexion": (-60.0 * DEG, 70.0 * DEG),
    "hip_adduction": (-30.0 * DEG, 20.0 * DEG),   # as the tinamou [TIN]
    "hip_rotation": (-40.0 * DEG, 40.0 * DEG),    # as the tinamou [TIN]
    # knee 144 deg of range [SAS], placed so that the standing knee is 40 deg from full extension [R]
    "knee_angle": None,  # set in knee_range()
    # ankle 119 deg of range [SAS], placed like the tinamou's (60 deg of extension from standing) [R]
    "ankle_angle": (-60.0 * DEG, 59.0 * DEG),
    "mtp_angle": (-80.0 * DEG, 60.0 * DEG),       # as the tinamou [TIN]
    # axial [R]: neck and tail generous, the back small (a deep, braced trunk [SA])
    "neck_dorsiflexion": (-45.0 * DEG, 45.0 * DEG),
    "neck_lateroflexion": (-40.0 * DEG, 40.0 * DEG),
    "back_lateroflexion": (-15.0 * DEG, 15.0 * DEG),
    "tail_proximal_dorsiflexion": (-30.0 * DEG, 30.0 * DEG),
    "tail_proximal_lateroflexion": (-30.0 * DEG, 30.0 * DEG),
    "tail_distal_dorsiflexion": (-30.0 * DEG, 30.0 * DEG),
    "tail_distal_lateroflexion": (-30.0 * DEG, 30.0 * DEG),
}
AXIAL = ["neck_dorsiflexion", "neck_lateroflexion", "back_lateroflexion", "tail_proximal_dorsiflexion",
         "tail_proximal_lateroflexion", "tail_distal_dorsiflexion", "tail_distal_lateroflexion"]
# PredSim-form limit torques for the axial coordinates [R]: the tinamou's hip adduction parameters (PredSim's
# human hip adduction) scaled like the limbs'.
AXIAL_PASSIVE = (-0.03, 14.94, 0.03, -14.94)


def knee_range():
    stand = STAND_FEMUR + standing_tibia_angle()  # included angle standing
    # extension to 180 - 4 = 176 deg included angle, 144 deg of range in all
    upper = math.radians(176.0) - stand
    return (upper - 144.0 * DEG, upper)


# ----------------------------------------------------------------- isometric scaling of the tinamou [AJ83]
# Lengths x S_L, masses x S_L^3, times x sqrt(S_L), forces x S_L^3, torques x S_L^4.
def scaled_time(t):
    return t * math.sqrt(S_L)


TAU_ACT, TAU_DEACT = scaled_time(T.TAU_ACT), scaled_time(T.TAU_DEACT)
# v_max in optimal fibre lengths per second: a speed (~ sqrt(L)) over a length (~ L).
V_MAX = T.V_MAX / math.sqrt(S_L)
# Contact: Simbody's Hertz force is (4/3) k sqrt(R) d^1.5 (1 + 1.5 c v): with R and d ~ L and F ~ L^3,
# k ~ L; c v dimensionless and v ~ sqrt(L), so c ~ 1/sqrt(L). Radius and centre ~ L (the tinamou's sphere under
# the middle of the digits, scaled).
CONTACT = dict(radius=T.CONTACT["radius"] * S_L, center=scale(T.CONTACT["center"], S_L),
               stiffness=T.CONTACT["stiffness"] * S_L, dissipation=T.CONTACT["dissipation"] / math.sqrt(S_L),
               static_friction=T.CONTACT["static_friction"], dynamic_friction=T.CONTACT["dynamic_friction"],
               viscous_friction=T.CONTACT["viscous_friction"] / math.sqrt(S_L),
               transition_velocity=T.CONTACT["transition_velocity"] * math.sqrt(S_L))
# Viscous friction (s/m) multiplies a speed into a friction coefficient: ~ 1/sqrt(L) like c (the line
# above), the transition velocity ~ sqrt(L).
# Joint damping (N m s/rad): torque ~ L^4 over angular speed ~ 1/sqrt(L): ~ L^4.5. Limit-torque gains ~ L^4,
# rates (1/rad) unchanged.
DAMPING = T.joint_damping() * S_L ** 4.5
GAIN_SCALE = S_L ** 4 * T.passive_scale()[0]  # from PredSim's human gains through the tinamou's factor

# Torque motors [SA]: tau = optimal_torque x a, first-order activation with PredSim's 0.035 s [P], scaled
# by isometry (x sqrt(S_L)) since the tinamou, the study's scaling source, has none [R]. Optimal torques [R]:
# each axial motor twice the gravitational moment of everything distal to its joint with the body
# horizontal (enough to hold and swing the segment, not to drive the gait); the MTP reserve the moment of
# one body weight at the contact sphere centre about the MTP.
MOTOR_TIME_CONSTANT = scaled_time(0.035)
AXIAL_MOTOR_FACTOR = 2.0

# ----------------------------------------------------------------- muscles
# 33 MTUs per leg [SA]: the theropod set of [CH02], each placed from the tinamou's path of its avian
# homologue (scaled into the Coelophysis segments, next column) or written here. Per entry: name, tinamou
# source muscle (or None), share of the leg's muscle mass [R], fibre length / mid-range MTU length [R],
# pennation (deg) [R], expected moment-arm signs (checked by --report; tp/tl proximal tail dorsi/latero),
# actions and notes, and a path override (None: the tinamou path, scaled and with the knee-extensor and
# flexor landmarks moved to this model's bones).
MUSCLES = [
    ("IT1", "IC", 0.050, 0.75, 0.0, "hf+ k+", "iliotibialis 1 (avian IC): hip F; knee E"),
    ("IT2", "ILPR", 0.060, 0.65, 0.0, "k+", "iliotibialis 2 (avian ILPR): hip F/E, AB; knee E"),
    ("IT3", "ILPO", 0.070, 0.60, 5.0, "hf- k+", "iliotibialis 3 (avian ILPO): hip E; knee E"),
    ("AMB", "AMB", 0.015, 0.35, 5.0, "k+", "ambiens: hip F/AD; knee E"),
    ("FMTE", "FMTL", 0.060, 0.30, 20.0, "k+", "femorotibialis externus (avian FMTL): knee E"),
    ("FMTI", "FMTM", 0.040, 0.30, 20.0, "k+", "femorotibialis internus (avian FMTM): knee E"),
    ("IFB", "ILFB", 0.040, 0.50, 5.0, "hf- k-", "iliofibularis (avian ILFB): hip E, AB; knee F"),
    ("IFE", "IFE", 0.020, 0.60, 10.0, "ha-", "iliofemoralis externus: hip AB [SA: stance and late swing]"),
    ("ITCa", "ITCa", 0.025, 0.50, 20.0, "hr+", "iliotrochantericus caudalis: hip F, internal rotation, AB "
                                           "[SA: stance and late swing]"),
    ("PIFI1", "IFI", 0.015, 0.80, 5.0, "ha+", "puboischiofemoralis internus 1 (avian IFI): hip F, AD"),
    ("PIFI2", "ITCr", 0.020, 0.60, 15.0, "hr+", "puboischiofemoralis internus 2 (avian ITCr): hip F, rotation"),
    ("PIFE1", None, 0.030, 0.55, 10.0, "hf+", "puboischiofemoralis externus 1 (from the pubis): hip F, AD"),
    ("PIFE2", None, 0.025, 0.55, 10.0, "hf+", "puboischiofemoralis externus 2 (from the pubis): hip F"),
    ("PIFE3", "OM", 0.015, 0.40, 25.0, "hr-", "puboischiofemoralis externus 3 (from the ischium; avian OM): hip "
                                          "external rotation"),
    ("ISTR", "ISF", 0.015, 0.50, 15.0, "hr-", "ischiotrochantericus (avian ISF): hip external rotation, E"),
    ("CFB", "CFP", 0.040, 0.60, 5.0, "hf-", "caudofemoralis brevis (avian CFP), from the caudal pelvis [SA]: hip E"),
    ("CFL", None, 0.110, 0.60, 5.0, "hf- tl+", "caudofemoralis longus (avian CFC), tail base to the fourth "
                                            "trochanter [SA, PC11]: hip E; bends the tail towards its side"),
    ("ADD1", "PIFML", 0.035, 0.60, 10.0, "hf- ha+", "adductor femoris 1 (avian PIFM): hip E, AD [SA: one stance "
                                                "burst]"),
    ("ADD2", "PIFML", 0.030, 0.60, 10.0, "hf- ha+", "adductor femoris 2 (avian PIFL): hip E, AD [SA: one stance "
                                                "burst]"),
    ("PIT", None, 0.020, 0.60, 5.0, "ha+ k-", "puboischiotibialis: hip AD; knee F"),
    ("FTI1", "FCM", 0.010, 0.65, 0.0, "hf- k-", "flexor tibialis internus 1: hip E; knee F"),
    ("FTI2", "FCM", 0.010, 0.65, 0.0, "hf- k-", "flexor tibialis internus 2: hip E; knee F"),
    ("FTI3", "FCM", 0.025, 0.65, 0.0, "hf- k-", "flexor tibialis internus 3 (avian FCM): hip E; knee F"),
    ("FTE", "FCLP", 0.040, 0.65, 0.0, "hf- k-", "flexor tibialis externus (avian FCLP): hip E; knee F"),
    ("GL", "GL", 0.050, 0.13, 22.0, "k- a-", "gastrocnemius lateralis: knee F; ankle E"),
    ("GM", "GIM", 0.045, 0.15, 20.0, "k- a-", "gastrocnemius medialis (avian GIM): knee F; ankle E"),
    ("TA", "TCt", 0.030, 0.20, 15.0, "a+", "tibialis anterior (avian TCt): ankle F"),
    ("EDL", "EDL", 0.015, 0.10, 20.0, "a+ m+", "extensor digitorum longus: ankle F; MTP E (one of the two MTUs "
                                           "across the MTP [SA])"),
    ("FDL", "FDL", 0.030, 0.08, 25.0, "a- m-", "flexor digitorum longus: ankle E; MTP F (the other MTU across "
                                           "the MTP [SA])"),
    ("FHL", None, 0.015, 0.08, 25.0, "k- a-", "flexor hallucis longus (from the distal femur to the hallux, "
                                          "which sits on the metatarsus): knee F; ankle E"),
    ("FL", "FB", 0.020, 0.20, 15.0, "a-", "fibularis longus: ankle E"),
    ("FB", None, 0.010, 0.20, 15.0, "a+", "fibularis brevis (crocodylian-like, to the lateral metatarsus): "
                                      "ankle F"),
    ("EHL", None, 0.010, 0.15, 15.0, "a+", "extensor hallucis longus (to the hallux on the metatarsus): ankle F"),
]
LEG_MUSCLE_FRACTION = 0.080  # one leg's MTU mass / body mass, as the tinamou [TIN]
SPECIFIC_TENSION, MUSCLE_DENSITY = T.SPECIFIC_TENSION, T.MUSCLE_DENSITY

# Link-frame scale factors from the tinamou's links to these (per axis: along the bone y, across x and z):
# each bone by its length ratio along, by S_L across. The pelvis: x by the ilium lengths (0.23 m against the
# tinamou's 0.075 m), y and z by S_L [R].
LIMB_LENGTHS = {"femur": (T.L_FEMUR, L_FEMUR), "tibio": (T.L_TIBIO, L_TIBIA), "tmt": (T.L_TMT, L_MT),
                "digits": (T.L_DIGITS, L_DIGITS)}
PELVIS_SCALE = (0.23 / 0.075, S_L, 0.8 * S_L)


def scaled_point(link, p):
    if link == "pelvis":
        q = T.pelvis_point(p)
        return ("trunk", (q[0] * PELVIS_SCALE[0], q[1] * PELVIS_SCALE[1], q[2] * PELVIS_SCALE[2]))
    lt, lc = LIMB_LENGTHS[link]
    name = {"femur": "femur", "tibio": "tibia", "tmt": "metatarsus", "digits": "digits"}[link]
    if link == "digits":
        return (name, (p[0] * lc / lt, p[1] * S_L, p[2] * S_L))
    return (name, (p[0] * S_L, p[1] * lc / lt, p[2] * S_L))


def tinamou_path(name):
    for e in T.MUSCLES:
        if e[0] == name:
            return [scaled_point(l, p) for l, p in e[6]]
    raise KeyError(name)


def caudal_point(k, along, down, lateral):
    """A point on caudal vertebra k (1-based): `along` its length from its cranial end (fraction), `down`
    below the centrum as a fraction of the local tail half-height, `lateral` m to the right."""
    i = k - 1
    _, b, _ = tail_section(i)
    return ("caudal_%02d" % k, (-along * caudal_lengths()[i], -down * b, lateral))


def own_paths():
    """The MTUs without a usable avian path, or with one moved (right side, link frames)."""
    fourth_trochanter = ("femur", (-0.012, -0.075, 0.004))
    return {
        # CFL [SA, PC11]: origin centroid on the haemal arches of caudal 9 (the origin taken to span caudals
        # 1-18, about 0.45 of the tail, as the Allosaurus range of [PC11] scaled to 41 caudals), a via point
        # below caudal 2, insertion on the fourth trochanter. It crosses the proximal tail joint and the hip.
        "CFL": [caudal_point(9, 0.5, 1.0, 0.012), caudal_point(2, 0.5, 1.1, 0.022),
                ("trunk", (-0.07, -0.03, 0.035)), fourth_trochanter],
        # PIFE1/2: from the cranial face of the (propubic) pubis, in front of the hip, to the cranial proximal
        # femur [CH02, R]: flexors with the femur 50 deg below the horizontal.
        "PIFE1": [("trunk", (0.14, -0.02, 0.030)), ("femur", (0.015, -0.040, 0.010))],
        "PIFE2": [("trunk", (0.12, -0.05, 0.022)), ("femur", (0.015, -0.060, 0.008))],
        # PIT: from the pubo-ischiadic apron below the hip to the medial proximal tibia [CH02, R].
        "PIT": [("trunk", (0.02, -0.10, 0.012)), ("tibia", (-0.010, -0.030, -0.014))],
        # FHL: from the distal femur behind the knee, behind the ankle, to the hallux on the medial metatarsus
        # [CH02, R]: the tinamou's FPP3 path to the hypotarsus, then the metatarsus.
        "FHL": tinamou_path("FPP3")[:5] + [("metatarsus", (-0.010, -0.090, -0.010))],
        # FB, EHL: in front of the ankle (the tinamou's TCt course) to the lateral and the medial metatarsus.
        "FB": [("tibia", (0.004, -0.060, 0.012)), tinamou_path("TCt")[1], ("metatarsus", (0.008, -0.030, 0.010))],
        "EHL": [("tibia", (0.010, -0.080, -0.004)), tinamou_path("TCt")[1],
                ("metatarsus", (0.009, -0.040, -0.010))],
        # ADD2: ADD1's course from a more caudal ischial origin [R].
        "ADD2": [("trunk", (-0.10, -0.06, 0.020)), ("femur", (-0.010, -0.055, -0.003))],
        # FTI1, FTI2: FTI3's course from the ilium's and the ischium's caudal ends [R].
        "FTI1": [("trunk", (-0.13, 0.045, 0.030)), ("femur", (-0.030, -0.110, 0.000)),
                 ("tibia", (-0.012, -0.045, -0.010))],
        "FTI2": [("trunk", (-0.11, -0.10, 0.018)), ("femur", (-0.028, -0.130, -0.004)),
                 ("tibia", (-0.012, -0.040, -0.012))],
    }


def muscle_path(entry, side="r"):
    name, src = entry[0], entry[1]
    pts = own_paths().get(name) or tinamou_path(src)
    out = []
    for link, p in pts:
        lname = link if link.startswith("caudal_") or link == "trunk" else link + "_" + side
        out.append((lname, p if side == "r" else mirror(p)))
    return out


# ----------------------------------------------------------------- skeleton
def standing_tibia_angle():
    """The tibia's angle below the horizontal that puts the hip at TARGET_HIP_HEIGHT (bisection)."""
    def height(theta):
        legs = L_FEMUR * math.sin(STAND_FEMUR) + L_TIBIA * math.sin(theta) + L_MT * math.sin(STAND_MT)
        return legs + CONTACT["radius"] - CONTACT["center"][1]
    lo, hi = math.radians(20.0), math.radians(89.0)
    for _ in range(100):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if height(mid) < TARGET_HIP_HEIGHT else (lo, mid)
    return 0.5 * (lo + hi)


def leg_joints(side):
    s = 1.0 if side == "r" else -1.0
    ax = (lambda a: a) if side == "r" else mirror_axis
    phi_femur = math.pi / 2 - STAND_FEMUR
    psi_tibia = -(math.pi / 2 - standing_tibia_angle())
    psi_mt = math.pi / 2 - STAND_MT
    return [
        ("femur_" + side, "trunk", "hip_" + side, (0.0, 0.0, s * HIP_HALF_WIDTH), (0.0, 0.0, phi_femur),
         [("rotation", ax((0, 0, 1)), "hip_flexion_" + side), ("rotation", ax((1, 0, 0)), "hip_adduction_" + side),
          ("rotation", ax((0, 1, 0)), "hip_rotation_" + side)]),
        ("tibia_" + side, "femur_" + side, "knee_angle_" + side, (0.0, -L_FEMUR, 0.0), (0.0, 0.0, psi_tibia - phi_femur),
         [("rotation", ax((0, 0, 1)), "knee_angle_" + side)]),
        ("metatarsus_" + side, "tibia_" + side, "ankle_angle_" + side, (0.0, -L_TIBIA, 0.0),
         (0.0, 0.0, psi_mt - psi_tibia), [("rotation", ax((0, 0, 1)), "ankle_angle_" + side)]),
        ("digits_" + side, "metatarsus_" + side, "mtp_angle_" + side, (0.0, -L_MT, 0.0), (0.0, 0.0, -psi_mt),
         [("rotation", ax((0, 0, 1)), "mtp_angle_" + side)]),
    ]


PELVIS_AXES = T.PELVIS_AXES
DORSI, LATERO = (0, 0, 1), (0, 1, 0)  # dorsiflexion about the lateral axis, lateroflexion about the vertical


def caudal_lengths():
    """41 vertebra lengths summing to L_TAIL [R]: proximal caudals short, mid caudals the longest, distal ones
    shortening, l_i ~ 1 + 0.6 sin(pi u^0.7), u the position along the tail."""
    w = [1.0 + 0.6 * math.sin(math.pi * ((i + 0.5) / N_CAUDALS) ** 0.7) for i in range(N_CAUDALS)]
    return [L_TAIL * x / sum(w) for x in w]


def caudal_starts():
    out, x = [], 0.0
    for l in caudal_lengths():
        out.append(x)
        x += l
    return out


def tail_section(i):
    """Mean semi-axes (height b, width c) of vertebra i's segment and its mass."""
    l = caudal_lengths()[i]
    s0, s1 = caudal_starts()[i] / L_TAIL, (caudal_starts()[i] + l) / L_TAIL
    b0, c0 = TAIL_SEMI_AXES
    # area ~ (1 - s)^2: its mean over [s0, s1]
    mean_sq = ((1 - s0) ** 3 - (1 - s1) ** 3) / (3 * (s1 - s0))
    area = math.pi * b0 * c0 * mean_sq
    shrink = math.sqrt(mean_sq)
    return TAIL_DENSITY * area * l, b0 * shrink, c0 * shrink


def distal_tail_vertebra():
    """The vertebra whose cranial end is nearest mid-tail: the distal tail joint sits there [SA]."""
    starts = caudal_starts()
    return min(range(1, N_CAUDALS), key=lambda i: abs(starts[i] - 0.5 * L_TAIL)) + 1


def axial_joints():
    out = [("thorax", "trunk", "back_lateroflexion", BACK_JOINT, (0.0, 0.0, 0.0),
            [("rotation", LATERO, "back_lateroflexion")]),
           ("neck", "thorax", "neck", NECK_JOINT, (0.0, 0.0, 0.0),
            [("rotation", DORSI, "neck_dorsiflexion"), ("rotation", LATERO, "neck_lateroflexion")])]
    k_distal = distal_tail_vertebra()
    for k in range(1, N_CAUDALS + 1):
        link = "caudal_%02d" % k
        if k == 1:
            out.append((link, "trunk", "tail_proximal", TAIL_BASE, (0.0, 0.0, 0.0),
                        [("rotation", DORSI, "tail_proximal_dorsiflexion"),
                         ("rotation", LATERO, "tail_proximal_lateroflexion")]))
            continue
        prev = "caudal_%02d" % (k - 1)
        origin = (-caudal_lengths()[k - 2], 0.0, 0.0)
        if k == k_distal:
            out.append((link, prev, "tail_distal", origin, (0.0, 0.0, 0.0),
                        [("rotation", DORSI, "tail_distal_dorsiflexion"),
                         ("rotation", LATERO, "tail_distal_lateroflexion")]))
        else:
            out.append((link, prev, "caudal_%02d_%02d" % (k - 1, k), origin, (0.0, 0.0, 0.0), []))
    return out


def all_joints():
    out = [("trunk", "ground", "ground_pelvis", (0.0, 0.0, 0.0), (0.0, 0.0, 0.0), PELVIS_AXES)]
    for side in ("r", "l"):
        out += leg_joints(side)
    return out + axial_joints()


def coordinate_names():
    return [a[2] for j in all_joints() for a in j[5]]


kind_of = T.kind_of


def coordinate_range(c):
    k = kind_of(c)
    return knee_range() if k == "knee_angle" else RANGES[k]


def link_poses(q):
    return skeleton.link_poses(all_joints(), q)


to_ground = skeleton.to_ground


def standing_height():
    poses = link_poses({})
    c = to_ground(poses, "digits_r", CONTACT["center"])
    return CONTACT["radius"] - c[1]


# ----------------------------------------------------------------- segments
Segment = T.Segment


def ellipsoid_inertia(m, semi):
    a, b, c = semi
    return ((m * (b * b + c * c) / 5, 0, 0), (0, m * (a * a + c * c) / 5, 0), (0, 0, m * (a * a + b * b) / 5))


def limb_segments():
    segs = {}
    lengths = {"femur": L_FEMUR, "tibiotarsus": L_TIBIA, "tarsometatarsus": L_MT}
    for key, L in lengths.items():
        m = BODY_MASS * LEG_FRACTION * LIMB_SHARE[key]
        c, rt, rl = T.SEGMENT_SHAPE[key]
        It, Il = m * (rt * L) ** 2, m * (rl * L) ** 2
        segs[LIMB_NAMES[key]] = Segment(m, (0.0, -c * L, 0.0), ((It, 0, 0), (0, Il, 0), (0, 0, It)))
    m = BODY_MASS * LEG_FRACTION * LIMB_SHARE["digits"]
    It, Il = m * (0.29 * L_DIGITS) ** 2, m * (0.10 * L_DIGITS) ** 2
    segs["digits"] = Segment(m, (0.4 * L_DIGITS, -0.002 * S_L, 0.0), ((Il, 0, 0), (0, It, 0), (0, 0, It)))
    return segs


def caudal_segments():
    out = []
    for i, l in enumerate(caudal_lengths()):
        m, b, c = tail_section(i)
        Ixx = m * (b * b + c * c) / 4
        Iyy = m * (c * c / 4 + l * l / 12)
        Izz = m * (b * b / 4 + l * l / 12)
        out.append(Segment(m, (-0.5 * l, 0.0, 0.0), ((Ixx, 0, 0), (0, Iyy, 0), (0, 0, Izz))))
    return out


def neck_segment():
    """Neck (a rod rising NECK_RISE from the joint) and skull (an ellipsoid at its end) as one body."""
    m = BODY_MASS * HEAD_NECK_FRACTION
    m_s, m_n = SKULL_SHARE * m, (1 - SKULL_SHARE) * m
    d = (math.cos(NECK_RISE), math.sin(NECK_RISE), 0.0)
    c_n = scale(d, 0.5 * L_NECK)
    c_s = add(scale(d, L_NECK), (0.4 * L_SKULL, -0.02, 0.0))
    com = scale(add(scale(c_n, m_n), scale(c_s, m_s)), 1.0 / m)
    # the neck rod's inertia about its own axis d, the skull an ellipsoid (0.5 L, 0.04, 0.03)
    rod = rot((0, 0, 1), NECK_RISE)
    In_local = ((m_n * 0.03 ** 2 / 2, 0, 0), (0, m_n * L_NECK ** 2 / 12, 0), (0, 0, m_n * L_NECK ** 2 / 12))
    In = matmul(rod, matmul(In_local, tuple(zip(*rod))))
    Is = ellipsoid_inertia(m_s, (0.5 * L_SKULL, 0.04, 0.03))
    I = [[In[i][j] + Is[i][j] for j in range(3)] for i in range(3)]
    for mass, pt in ((m_n, c_n), (m_s, c_s)):
        r = sub(pt, com)
        rr = sum(x * x for x in r)
        for i in range(3):
            for j in range(3):
                I[i][j] += mass * ((rr if i == j else 0.0) - r[i] * r[j])
    return Segment(m, com, tuple(tuple(r) for r in I)), c_s


def axial_masses():
    legs = 2 * BODY_MASS * LEG_FRACTION
    tail = sum(s.mass for s in caudal_segments())
    head_neck = BODY_MASS * HEAD_NECK_FRACTION
    rest = BODY_MASS - legs - tail - head_neck
    return {"trunk": TRUNK_SHARE * rest, "thorax": (1 - TRUNK_SHARE) * rest, "neck": head_neck, "tail": tail}


def trunk_segment():
    m = axial_masses()["trunk"]
    return Segment(m, TRUNK_COM, ellipsoid_inertia(m, TRUNK_SEMI))


def thorax_segment():
    m = axial_masses()["thorax"]
    return Segment(m, THORAX_COM, ellipsoid_inertia(m, THORAX_SEMI))


def all_segments():
    """{link: Segment in its link frame}."""
    segs = {"trunk": trunk_segment(), "thorax": thorax_segment(), "neck": neck_segment()[0]}
    for side in ("r", "l"):
        for key, s in limb_segments().items():
            segs[key + "_" + side] = s if side == "r" else Segment(s.mass, mirror(s.com), s.inertia)
    for k, s in enumerate(caudal_segments()):
        segs["caudal_%02d" % (k + 1)] = s
    return segs


def whole_body_com(q):
    poses = link_poses(q)
    tot, m = (0.0, 0.0, 0.0), 0.0
    for link, s in all_segments().items():
        tot = add(tot, scale(to_ground(poses, link, s.com), s.mass))
        m += s.mass
    return scale(tot, 1.0 / m), m


# ----------------------------------------------------------------- muscles (parameters, geometry)
def spanned(path):
    return skeleton.spanned(all_joints(), [l for l, _ in path])


def mtu_length(path, q):
    return skeleton.path_length(all_joints(), path, q)


def mid_range(coords):
    return {c: 0.5 * sum(coordinate_range(c)) for c in coords}


def moment_arms(path, q, coords, h=1e-6):
    return skeleton.moment_arms(all_joints(), path, q, coords, h)


class Mtu:
    def __init__(self, entry):
        self.entry = entry
        self.name, self.source, self.share, self.fibre_ratio, pen, self.expected, self.note = entry
        self.path = muscle_path(entry)
        self.coords = spanned(self.path)
        self.mass = self.share * LEG_MUSCLE_FRACTION * BODY_MASS
        self.l_mid = mtu_length(self.path, mid_range(self.coords))
        self.l_opt = self.fibre_ratio * self.l_mid
        self.alpha = pen * DEG
        self.pcsa = self.mass * math.cos(self.alpha) / (MUSCLE_DENSITY * self.l_opt)
        self.f_max = SPECIFIC_TENSION * self.pcsa
        self.l_ts = self.l_mid - self.l_opt * math.cos(self.alpha)


def mtus():
    return [Mtu(e) for e in MUSCLES]


SIGN_KEYS = dict(T.SIGN_KEYS, tp="tail_proximal_dorsiflexion", tl="tail_proximal_lateroflexion")


def expected_signs(m):
    out = {}
    for tok in m.expected.split():
        c = SIGN_KEYS[tok[:-1]]
        out[c if c.startswith("tail") else c + "_r"] = 1 if tok[-1] == "+" else -1
    return out


def geometry_check(samples=300):
    rows = []
    rng = random.Random(1)
    for m in mtus():
        exp = expected_signs(m)
        stand = moment_arms(m.path, {}, m.coords)
        share = {}
        for c, sgn in exp.items():
            good = 0
            for _ in range(samples):
                q = {}
                for k in m.coords:
                    lo, hi = coordinate_range(k)
                    q[k] = rng.uniform(lo + 0.1 * (hi - lo), hi - 0.1 * (hi - lo))
                good += 1 if sgn * moment_arms(m.path, q, [c])[c] > 0 else 0
            share[c] = good / samples
        rows.append((m, stand, share))
    return rows


def short_coord(c):
    return {"hip_flexion": "hip flex", "hip_adduction": "hip add", "hip_rotation": "hip rot", "knee_angle": "knee",
            "ankle_angle": "ankle", "mtp_angle": "MTP", "tail_proximal_dorsiflexion": "tail dorsi",
            "tail_proximal_lateroflexion": "tail latero"}[kind_of(c)]


def print_report():
    print("S_L %.4f; standing hip height %.4f m; tibia %.1f deg below horizontal" % (
        S_L, standing_height(), standing_tibia_angle() / DEG))
    com, m = whole_body_com({"pelvis_ty": standing_height()})
    print("mass %.4f kg; whole-body COM %s; contact centre x %.4f" % (
        m, v3(com), to_ground(link_poses({"pelvis_ty": standing_height()}), "digits_r", CONTACT["center"])[0]))
    print("axial masses", {k: round(v, 4) for k, v in axial_masses().items()})
    bad = 0
    for m, stand, share in geometry_check():
        exp = expected_signs(m)
        flag = ""
        if any(exp[c] * stand[c] <= 0 for c in exp) or any(v < 0.85 for v in share.values()):
            flag = "  <-- CHECK"
            bad += 1
        print("%-6s F %7.1f N l_opt %6.1f mm | %s | %s%s" % (
            m.name, m.f_max, 1e3 * m.l_opt,
            " ".join("%s %+.1f" % (short_coord(c), 1e3 * stand[c]) for c in m.coords),
            " ".join("%s:%.0f%%" % (short_coord(c), 100 * v) for c, v in share.items()), flag))
    print("%d flagged" % bad)


# ----------------------------------------------------------------- passive torques and motors
def limit_torque(kind):
    k1, k2, k3, k4 = AXIAL_PASSIVE if kind in AXIAL else T.PREDSIM_PASSIVE[kind]
    lo, hi = coordinate_range(kind)
    margin = 0.1 * (hi - lo)
    return dict(lower_angle=lo + margin, upper_angle=hi - margin, lower_gain=k3 * GAIN_SCALE, lower_rate=-k4,
                upper_gain=-k1 * GAIN_SCALE, upper_rate=k2)


def distal_mass_moment(links):
    """Gravitational moment (N m) about the first link's parent joint of the links, body horizontal."""
    poses = link_poses({"pelvis_ty": standing_height()})
    segs = all_segments()
    joint = {j[0]: j for j in all_joints()}[links[0]]
    R, p = poses[joint[1]]
    centre = add(p, matvec(R, joint[3]))
    return sum(segs[l].mass * G * abs(to_ground(poses, l, segs[l].com)[0] - centre[0]) for l in links)


def motors():
    caudals = ["caudal_%02d" % k for k in range(1, N_CAUDALS + 1)]
    distal = caudals[distal_tail_vertebra() - 1:]
    tail_p = AXIAL_MOTOR_FACTOR * distal_mass_moment(caudals)
    tail_d = AXIAL_MOTOR_FACTOR * distal_mass_moment(distal)
    neck = AXIAL_MOTOR_FACTOR * distal_mass_moment(["neck"])
    back = AXIAL_MOTOR_FACTOR * distal_mass_moment(["thorax", "neck"])
    out = [("neck_dorsiflexion", neck), ("neck_lateroflexion", neck), ("back_lateroflexion", back),
           ("tail_proximal_dorsiflexion", tail_p), ("tail_proximal_lateroflexion", tail_p),
           ("tail_distal_dorsiflexion", tail_d), ("tail_distal_lateroflexion", tail_d)]
    out = [("motor_" + c, c, t) for c, t in out]
    lever = CONTACT["center"][0]
    for side in ("r", "l"):
        out.append(("mtp_reserve_" + side, "mtp_angle_" + side, BODY_MASS * G * lever))
    return out


# ----------------------------------------------------------------- URDF writer
def link_xml(name, seg, note):
    return ["  <!-- %s -->" % note, '  <link name="%s">' % name, "    <inertial>",
            '      <origin xyz="%s" rpy="0 0 0"/>' % v3(seg.com), '      <mass value="%s"/>' % f(seg.mass),
            "      <inertia %s/>" % inertia_attrs(seg.inertia), "    </inertial>", "  </link>"]


def coordinate_xml(name):
    kind = kind_of(name)
    lo, hi = coordinate_range(name)
    attrs = 'name="%s" lower="%s" upper="%s"' % (name, f(lo), f(hi))
    if name == "pelvis_ty":
        attrs += ' default="%s"' % f(standing_height())
    if kind.startswith("pelvis"):
        return ["  <predgait:coordinate %s/>" % attrs]
    attrs += ' damping="%s"' % f(DAMPING)
    lt = limit_torque(kind)
    return ["  <predgait:coordinate %s>" % attrs,
            "    <predgait:limit_torque %s/>" % " ".join('%s="%s"' % (k, f(lt[k])) for k in (
                "lower_angle", "upper_angle", "lower_gain", "lower_rate", "upper_gain", "upper_rate")),
            "  </predgait:coordinate>"]


def joint_xml(link, parent, jname, xyz, rpy, axes):
    head = ['  <joint name="%s" type="%s">' % (jname, "fixed" if not axes else "revolute" if len(axes) == 1
                                                 else "floating"),
            '    <parent link="%s"/>' % parent, '    <child link="%s"/>' % link]
    if parent != "ground":
        head.append('    <origin xyz="%s" rpy="%s"/>' % (v3(xyz), v3(rpy)))
    if len(axes) == 1:
        kind, axis, c = axes[0]
        lo, hi = coordinate_range(c)
        return head + ['    <axis xyz="%s"/>' % v3(axis),
                       '    <limit lower="%s" upper="%s" effort="0" velocity="0"/>' % (f(lo), f(hi)),
                       '    <dynamics damping="%s"/>' % f(DAMPING), "  </joint>"]
    return head + ['    <predgait:axis type="%s" xyz="%s" coordinate="%s"/>' % (k, v3(a), c)
                   for k, a, c in axes] + ["  </joint>"]


def urdf():
    segs = all_segments()
    notes = {"trunk": "caudal trunk: pelvis, sacrum, hip region; origin midway between the acetabula, axes level "
                      "with the ground standing (pelvis_ty is the hip height)",
             "thorax": "thorax: ribcage, viscera, the forelimbs locked tucked; origin at the back joint",
             "neck": "neck and head as one segment; origin at the cervicodorsal junction"}
    out = ['<?xml version="1.0"?>',
           "<!-- Coelophysis bauri, 13.1 kg: a reconstruction of the model of Bishop et al. 2021 (Sci Adv",
           "     7:eabi7348). Generated by models/tools/make_coelophysis.py; every number and its source is in",
           "     docs/models/coelophysis.md. Edit the script, not this file. -->",
           '<robot name="coelophysis" xmlns:predgait="%s">' % T.NS,
           '  <predgait:gravity xyz="0 -%s 0"/>' % f(G), '  <predgait:ground_plane height="0"/>',
           '  <link name="ground"/>']
    for j in all_joints():
        link = j[0]
        seg = segs[link]
        if link.startswith("caudal_"):
            note = "caudal vertebra %d and its share of the tail; origin at its cranial end" % int(link[7:])
        elif link in notes:
            note = notes[link]
        else:
            note = "%s: link frame at the proximal joint centre, -y along the bone" % link[:-2]
        inertia = seg.inertia if not link.endswith("_l") else sided_inertia(seg.inertia, "l")
        out += link_xml(link, Segment(seg.mass, seg.com, inertia), note)
        o_rpy = j[4] if not link.endswith("_l") else (-j[4][0], -j[4][1], j[4][2])
        out += joint_xml(link, j[1], j[2], j[3], o_rpy, j[5])
    out.append("  <!-- Coordinates: 0 is the standing pose; ranges, damping and passive limit torques: see the docs -->")
    for c in coordinate_names():
        out += coordinate_xml(c)
    out.append("  <!-- 33 MTUs per leg (the simple MTU model's F_max and l_rest come from the problem) -->")
    for side in ("r", "l"):
        for m in mtus():
            out.append('  <predgait:muscle name="%s_%s" f_max="%s" l_opt="%s" l_ts="%s" alpha_opt="%s" v_max="%s" '
                       'tau_act="%s" tau_deact="%s">' % (m.name, side, f(m.f_max), f(m.l_opt), f(m.l_ts), f(m.alpha),
                                                          f(V_MAX), f(TAU_ACT), f(TAU_DEACT)))
            for link, p in muscle_path(m.entry, side):
                out.append('    <predgait:point link="%s" xyz="%s"/>' % (link, v3(p)))
            out.append("  </predgait:muscle>")
    out.append("  <!-- One contact sphere per digits segment [SA] -->")
    c = CONTACT
    for side in ("r", "l"):
        centre = c["center"] if side == "r" else mirror(c["center"])
        out.append('  <predgait:contact name="contact_%s" link="digits_%s" xyz="%s" radius="%s" stiffness="%s" '
                   'dissipation="%s" static_friction="%s" dynamic_friction="%s" viscous_friction="%s" '
                   'transition_velocity="%s"/>' % (side, side, v3(centre), f(c["radius"]), f(c["stiffness"]),
                                                   f(c["dissipation"]), f(c["static_friction"]),
                                                   f(c["dynamic_friction"]), f(c["viscous_friction"]),
                                                   f(c["transition_velocity"])))
    out.append("  <!-- Ideal torque motors: the 7 axial coordinates and a reserve on each MTP [SA] -->")
    for name, coord, torque in motors():
        out.append('  <predgait:motor name="%s" coordinate="%s" optimal_torque="%s" time_constant="%s"/>' % (
            name, coord, f(torque), f(MOTOR_TIME_CONSTANT)))
    out.append("</robot>")
    return "\n".join(out) + "\n"


# ----------------------------------------------------------------- docs
FIT_BEGIN, FIT_END = T.FIT_BEGIN, T.FIT_END


def deg(x):
    return "%.1f" % (x / DEG)


def fit_section(fit_table_file):
    if fit_table_file:
        return "```\n" + open(fit_table_file).read().rstrip("\n") + "\n```"
    if os.path.exists(DOC_PATH):
        text = open(DOC_PATH).read()
        if FIT_BEGIN in text and FIT_END in text:
            return text[text.index(FIT_BEGIN) + len(FIT_BEGIN):text.index(FIT_END)].strip("\n")
    return ("(not yet fitted: run `predgait fit-muscles models/coelophysis/coelophysis.urdf` and pass its output to "
            "this script with --fit-table)")


def doc(fit_table_file=None):
    L = []
    a = L.append
    h = standing_height()
    segs = all_segments()
    am = axial_masses()
    com, total = whole_body_com({"pelvis_ty": h})
    poses = link_poses({"pelvis_ty": h})
    contact_x = to_ground(poses, "digits_r", CONTACT["center"])[0]
    a("# Coelophysis: numbers and sources")
    a("")
    a("Generated by `models/tools/make_coelophysis.py` together with `models/coelophysis/coelophysis.urdf` and the "
      "model-variant files `models/coelophysis/variants/*.json`; edit the script and re-run it (`python3 "
      "models/tools/make_coelophysis.py [--fit-table FILE]`), never the generated files. `--report` prints the "
      "geometry check of the muscle paths. The run problem is `models/coelophysis/coelophysis_run.json`.")
    a("")
    a("A 3D musculoskeletal model of *Coelophysis bauri* standing in for the model of [SA], whose file (its Data "
      "S2) is not reachable here. It is a **reconstruction**: the topology, body mass, degrees of freedom, actuator "
      "set and contact follow [SA]; bone lengths [PC16]; body length and leg mass fraction [H18]; the number of "
      "caudal vertebrae [R09]; contact, time constants, damping and passive torques are the tinamou's [TIN] "
      "scaled by isometry [AJ83]; everything else is marked [R] with its derivation. Treat every [R] number as "
      "a modelling assumption.")
    a("")
    a("## Sources")
    a("")
    for key in ("SA", "SAS", "PC16", "H18", "R09", "CH02", "PC11", "AJ83", "TIN", "P", "R"):
        a("* **[%s]** %s." % (key, SOURCES[key]))
    a("")
    a("## Isometric scaling from the tinamou [AJ83]")
    a("")
    a("Length scale S_L = (M_coelophysis / M_tinamou)^(1/3) = (%.1f / %.3f)^(1/3) = %.4f; under dynamic "
      "similarity lengths scale with S_L, masses and forces with S_L^3, times with sqrt(S_L), speeds with "
      "sqrt(S_L), torques with S_L^4. Applied to:" % (BODY_MASS, T.BODY_MASS, S_L))
    a("")
    rows = [
        ("activation / deactivation time constant", "%s / %s s" % (f(T.TAU_ACT), f(T.TAU_DEACT)),
         "x sqrt(S_L)", "%s / %s s" % (f(TAU_ACT), f(TAU_DEACT))),
        ("maximum contraction velocity", "%s l_opt/s" % f(T.V_MAX), "/ sqrt(S_L) (a speed over a length)",
         "%s l_opt/s" % f(V_MAX)),
        ("contact stiffness k", "%s" % f(T.CONTACT["stiffness"]),
         "x S_L (Hertz: F = 4/3 k sqrt(R) d^1.5 ~ L^3 with R, d ~ L)", "%s" % f(CONTACT["stiffness"])),
        ("contact dissipation c", "%s s/m" % f(T.CONTACT["dissipation"]), "/ sqrt(S_L) (c v dimensionless)",
         "%s s/m" % f(CONTACT["dissipation"])),
        ("viscous friction", "%s s/m" % f(T.CONTACT["viscous_friction"]), "/ sqrt(S_L)",
         "%s s/m" % f(CONTACT["viscous_friction"])),
        ("friction transition velocity", "%s m/s" % f(T.CONTACT["transition_velocity"]), "x sqrt(S_L)",
         "%s m/s" % f(CONTACT["transition_velocity"])),
        ("contact sphere radius; centre in the digits frame", "%s m; %s" % (f(T.CONTACT["radius"]),
                                                                         v3(T.CONTACT["center"])), "x S_L",
         "%s m; %s" % (f(CONTACT["radius"]), v3(CONTACT["center"]))),
        ("joint damping", "%s N m s/rad" % f(T.joint_damping()), "x S_L^4.5 (torque ~ L^4, angular speed ~ "
                                                                 "L^-1/2)", "%s N m s/rad" % f(DAMPING)),
        ("limit-torque gains (rates unchanged)", "PredSim's human gains x %.4g" % T.passive_scale()[0], "x S_L^4",
         "PredSim's human gains x %.4g" % GAIN_SCALE),
        ("motor time constant", "(none on the tinamou; PredSim's 0.035 s [P])", "x sqrt(S_L)",
         "%s s" % f(MOTOR_TIME_CONSTANT)),
    ]
    a(md_table(("quantity", "tinamou [TIN]", "scaling", "Coelophysis"), rows))
    a("")
    a("## Segments")
    a("")
    rows = []
    for link in ("trunk", "thorax", "neck", "femur_r", "tibia_r", "metatarsus_r", "digits_r"):
        sgm = segs[link]
        I = sgm.inertia
        rows.append(("`%s`" % link, "%.4f" % sgm.mass, "%.2f" % (100 * sgm.mass / BODY_MASS), v3(sgm.com),
                     "%s %s %s" % (f(I[0][0]), f(I[1][1]), f(I[2][2]))))
    tail = [segs["caudal_%02d" % k] for k in range(1, N_CAUDALS + 1)]
    rows.append(("`caudal_01` .. `caudal_41` (tail)", "%.4f" % sum(t.mass for t in tail),
                 "%.2f" % (100 * sum(t.mass for t in tail) / BODY_MASS), "each at its vertebra's middle",
                 "elliptic cylinders"))
    a(md_table(("link", "mass kg", "% body mass", "COM in link frame (m)", "inertia about COM Ixx Iyy Izz (kg m^2)"),
               rows))
    a("")
    a("**Sum of segment masses %.4f kg against the 13.1 kg of [SA]** (the study's file: 13.115 kg [SAS]). Each leg "
      "%.3f kg = 1.20/10.3 of body mass [H18]; axial body: trunk %.3f, thorax %.3f (with the forelimbs, 2 x %.3f "
      "kg [H18, SA]), neck and head %.3f, tail %.3f kg." % (
          total, BODY_MASS * LEG_FRACTION, am["trunk"], am["thorax"], BODY_MASS * ARM_FRACTION, am["neck"],
          am["tail"]))
    a("")
    a("Derivations [R]:")
    a("")
    a("* Leg bones [PC16] AMNH 7223: femur %.0f, tibia %.0f, metatarsal III %.0f mm; digits %.0f mm (0.8 x "
      "metatarsal III, digit III with claw) [R]. Leg segment masses share the leg's mass as the tinamou's do "
      "(thigh : shank : metatarsus : digits = 6.1 : 3.4 : 0.9 : 0.45); COM positions and radii of gyration as "
      "fractions of the segment length are the tinamou's [TIN]."
      % (1e3 * L_FEMUR, 1e3 * L_TIBIA, 1e3 * L_MT, 1e3 * L_DIGITS))
    a("* Axial lengths: skull %.2f m, neck %.2f m rising %.0f deg, gleno-acetabular distance %.2f m, tail %.2f m "
      "from the last sacral vertebra 0.09 m behind the acetabulum: %.2f m nose to tail tip against %.2f m [H18]."
      % (L_SKULL, L_NECK, NECK_RISE / DEG, GA_DISTANCE, L_TAIL,
         L_SKULL + L_NECK + GA_DISTANCE + 0.09 + L_TAIL, 2.52))
    a("* **Tail**: %d caudal vertebrae [R09], one link each, welded by fixed joints (`caudal_KK_LL`) except the "
      "proximal tail joint `tail_proximal` (trunk to caudal 1, [SA]) and the distal tail joint `tail_distal` "
      "before caudal %d, the vertebra whose cranial end is nearest mid-tail (%.3f m of %.2f m) [SA]. Vertebra "
      "lengths l_i ~ 1 + 0.6 sin(pi u^0.7) (u the position along the tail; %.1f mm proximally, %.1f mm at the "
      "longest, %.1f mm at the tip) [R]. Each vertebra's mass is the volume of its stretch of a tapering body: "
      "an elliptic cross-section whose semi-axes fall linearly from %.3f m (height) x %.3f m (width) at the base "
      "to 0 at the tip, density %.0f kg/m^3, i.e. rho pi b0 c0 times the mean of (1 - s)^2 over the vertebra; "
      "inertia of an elliptic cylinder of the mean semi-axes [R]. Predgait merges the welded links into the two "
      "rigid tail bodies at load time (`predgait info` lists 53 links, the kinematic tree has 25 nodes), so the "
      "chain costs nothing at solve time; it exists so that model edits can move a tail joint to another "
      "vertebra (the distal-tail-joints variant)."
      % (N_CAUDALS, distal_tail_vertebra(), caudal_starts()[distal_tail_vertebra() - 1], L_TAIL,
         1e3 * caudal_lengths()[0], 1e3 * max(caudal_lengths()), 1e3 * caudal_lengths()[-1], TAIL_SEMI_AXES[0],
         TAIL_SEMI_AXES[1], TAIL_DENSITY))
    a("* Head and neck %.0f %% of body mass (skull %.0f %% of it): a rod and an ellipsoid [R]. The rest of the axial "
      "mass: trunk %.0f %%, thorax %.0f %% [R]; trunk and thorax inertias of solid ellipsoids of semi-axes %s and %s "
      "m [R]." % (100 * HEAD_NECK_FRACTION, 100 * SKULL_SHARE, 100 * TRUNK_SHARE, 100 * (1 - TRUNK_SHARE),
                  v3(TRUNK_SEMI), v3(THORAX_SEMI)))
    a("* **Whole-body COM** standing: %.1f mm cranial of the hips and %.1f mm above the ground. [H18] puts it 27.2 %% "
      "of the gleno-acetabular distance in front of the acetabulum, i.e. %.0f mm with this model's %.2f m: ours is "
      "%.0f mm further caudal (the reconstructed tail is heavy, %.1f %% of body mass). The contact sphere centres "
      "stand %.1f mm cranial of the hips, so the standing pose is not statically balanced; the gait problem does "
      "not need it to be." % (1e3 * com[0], 1e3 * com[1], 1e3 * 0.272 * GA_DISTANCE, GA_DISTANCE,
                              1e3 * (0.272 * GA_DISTANCE - com[0]), 100 * am["tail"] / BODY_MASS, 1e3 * contact_x))
    a("")
    a("## Joints, coordinates and the standing pose")
    a("")
    a("Conventions as the tinamou's (docs/models/tinamou.md): x forward, y up, z right; every coordinate 0 in the "
      "standing pose; positive hip flexion, adduction, internal rotation, knee extension, ankle flexion, MTP "
      "extension; the left side mirrored. Axial coordinates: dorsiflexion about the lateral (z) axis, lateroflexion "
      "about the vertical (y) axis of the joint frame; predgait derives their mirror signs from the axes: every "
      "lateroflexion maps to itself with sign -1, every dorsiflexion with +1 (`predgait info`).")
    a("")
    rows = []
    for link, parent, jname, xyz, rpy, axes in all_joints():
        if not axes:
            continue
        rows.append(("`%s`" % jname, "`%s` -> `%s`" % (parent, link), v3(xyz), v3(rpy), ", ".join(c for _, _, c in axes)))
    a(md_table(("joint", "parent -> child", "origin in parent (m)", "origin rpy (rad)", "coordinates"), rows))
    a("")
    a("Standing pose [R]: femur %s deg and metatarsus %s deg below the horizontal (cranioventral), the tibia %s deg "
      "(caudoventral), solved so that the **standing hip height is %.3f m**, the study's mid-stance value [SA] (knee "
      "included angle %s deg, ankle %s deg; h / leg length = %.2f, the tinamou's crouch is 0.80)."
      % (deg(STAND_FEMUR), deg(STAND_MT), deg(standing_tibia_angle()), h, deg(STAND_FEMUR + standing_tibia_angle()),
         deg(standing_tibia_angle() + STAND_MT), h / (L_FEMUR + L_TIBIA + L_MT)))
    a("")
    rows = []
    for c in coordinate_names():
        if c.endswith("_l"):
            continue
        lo, hi = coordinate_range(c)
        rows.append(("`%s`" % c, "%s .. %s" % (f(lo), f(hi)),
                     "" if c in ("pelvis_tx", "pelvis_ty", "pelvis_tz") else "%s .. %s" % (deg(lo), deg(hi))))
    a(md_table(("coordinate (right; left identical)", "range", "deg"), rows))
    a("")
    a("Ranges [R]: the knee's 144 deg and the ankle's 119 deg of range are the study file's [SAS] (placed so that "
      "the knee extends to a 176 deg included angle and the ankle extends 60 deg from standing); hip flexion 130 deg "
      "of range (the file's flexion reaches 83 deg [SAS], from its own zero); hip ab-adduction, rotation and the MTP "
      "as the tinamou; axial ranges generous except the back (+-15 deg: a deep, braced trunk [SA]). Damping %s N m "
      "s/rad on every joint coordinate; limit torques PredSim's form with the tinamou's parameters scaled (gains "
      "x S_L^4), starting 10 %% of the range inside each bound; the axial coordinates take the hip adduction's "
      "parameters [R]." % f(DAMPING))
    a("")
    a("## Muscles")
    a("")
    a("33 MTUs per leg [SA], the theropod set of [CH02] (IT1-3 iliotibiales, AMB, FMTE/FMTI femorotibiales, IFB, "
      "IFE, ITCa, PIFI1-2 and PIFE1-3 puboischiofemorales, ISTR, CFB, CFL, ADD1-2, PIT, FTI1-3, FTE, GL, GM, TA, "
      "EDL, FDL, FHL, FL, FB, EHL). Only EDL and FDL cross the MTP [SA] (the hallux muscles FHL and EHL insert on "
      "the metatarsus link, which carries the hallux). The **CFL** runs from the haemal arches of caudal 9 (the "
      "centroid of an origin taken to span caudals 1-18 [R, after PC11]) past a via point below caudal 2 and one "
      "beside the ischium to the fourth trochanter: it crosses the proximal tail joint and the hip [SA]. The "
      "**CFB** runs from the caudal pelvis (postacetabular ilium) to the proximal femur [SA].")
    a("")
    a("Paths [R]: each MTU with an avian homologue takes the tinamou's path of that muscle (column 'from'), its "
      "points scaled into this model's segments (limb points by the bone-length ratio along the bone and S_L "
      "across it; pelvis points x %.2f craniocaudally (the theropod ilium, 0.23 m), x %.2f dorsoventrally, x %.2f "
      "laterally); PIFE1-2, PIT, FHL, FB, EHL, ADD2, FTI1-2 and the CFL are placed here. The simple MTU model used "
      "by the study, F = F_max (a + P), needs only the path: F_max = 2.15 body weights and k_MTU = 2 come from the "
      "problem, l_rest is the MTU length with every spanned coordinate mid-range. The Hill-type parameters in the "
      "file (for `--muscle-model hill`) follow the tinamou's recipe [TIN]: one leg's MTU mass %.0f %% of body mass, "
      "shared by the column 'share' [R], PCSA = m cos(alpha) / (rho l_f), F_max = 0.3 MPa x PCSA, l_opt = l_f = "
      "ratio x mid-range MTU length, l_ts = l_mid - l_opt cos(alpha)."
      % (PELVIS_SCALE[0], PELVIS_SCALE[1], PELVIS_SCALE[2], 100 * LEG_MUSCLE_FRACTION))
    a("")
    rows = []
    check = {m.name: (st, sh) for m, st, sh in geometry_check()}
    for m in mtus():
        st, sh = check[m.name]
        rows.append(("`%s`" % m.name, m.source or "(here)", "%.3f" % m.share, "%.1f" % m.f_max,
                     "%.1f" % (1e3 * m.l_opt), "%.1f" % (1e3 * m.l_ts),
                     "; ".join("%s %+.1f" % (short_coord(c), 1e3 * st[c]) for c in m.coords),
                     " ".join("%s%s %.0f%%" % (short_coord(c), "+" if v > 0 else "-", 100 * sh[c])
                              for c, v in expected_signs(m).items()), m.note))
    a(md_table(("MTU", "from", "share", "Hill F_max N", "l_opt mm", "l_ts mm", "moment arms standing (mm)",
                "expected sign held (central 80 % of ranges)", "actions and notes"), rows))
    a("")
    a("PIFE1 and PIFE2 flex the hip standing but turn to extensors with the hip well flexed (their sign holds in "
      "about 60 %% of the central postures): with the femur 50 deg below the horizontal a pubic origin sits close to "
      "the hip's line of action. All other expected signs hold in at least 85 %% of the central postures.")
    a("")
    a("## Contact and motors")
    a("")
    a("One sphere per digits segment [SA] (`contact_r`, `contact_l`), the tinamou's scaled (table above): radius %s "
      "m, centre %s m in the digits frame, stiffness %s, dissipation %s s/m, friction 0.8 / 0.8 / %s s/m, transition "
      "velocity %s m/s." % (f(CONTACT["radius"]), v3(CONTACT["center"]), f(CONTACT["stiffness"]),
                            f(CONTACT["dissipation"]), f(CONTACT["viscous_friction"]), f(CONTACT["transition_velocity"])))
    a("")
    rows = [("`%s`" % n, "`%s`" % c, f(t)) for n, c, t in motors()]
    a(md_table(("motor", "coordinate", "optimal torque N m"), rows))
    a("")
    a("Ideal torque motors, tau = optimal_torque x a, first-order activation with time constant %s s [SA, P, scaled]. "
      "Optimal torques [R]: an axial motor %.0f x the gravitational moment of everything distal to its joint with "
      "the body horizontal; the MTP reserve the moment of one body weight at the contact sphere centre about the "
      "MTP. The motors' activation cost (squared, weight 1) is in the objective with the muscles' [SA]; the "
      "maximum-speed criterion compares the reserve's torque with the external MTP moment at mid-stance "
      "(docs/gait-problem.md)." % (f(MOTOR_TIME_CONSTANT), AXIAL_MOTOR_FACTOR))
    a("")
    a("## Variants (model-variant files)")
    a("")
    a("Written by this script into `models/coelophysis/variants/` as model edits (docs/model-edits.md), applied by "
      "the library (`--variant NAME` of coelophysis_run and coelophysis_max_speed, `predgait info MODEL --edits "
      "FILE`):")
    a("")
    for name, v in variants().items():
        a("* `%s` (`%s`): %s." % (v["name"], name, v["description"]))
    a("")
    a("## Fit quality")
    a("")
    T.doc_tail(a, fit_section(fit_table_file), WEAKEST)
    return "\n".join(L)


WEAKEST = [
    "Segment masses, COMs and inertias of the axial body and the tail taper (all [R]): the study's segment "
    "properties were not available. The whole-body COM sits behind Henderson's estimate [H18].",
    "Muscle paths: the avian (tinamou) paths scaled into theropod bones, not digitised from Coelophysis bones; "
    "the CFL's origin extent is assumed (after [PC11]); fixed via points stand in for wrapping surfaces.",
    "Joint ranges other than the knee and ankle widths of [SAS]; the axial ranges and passive torques.",
    "Motor optimal torques (the study's were not available): they set how costly the axial motors and the MTP "
    "reserve are, and so the maximum-speed criterion.",
    "Contact sphere: the tinamou's scaled, not the study's sphere.",
]


# ----------------------------------------------------------------- model variants (model-edit files)
VARIANT_DIR = os.path.join(ROOT, "models", "coelophysis", "variants")
ALT_PROXIMAL_VERTEBRA = 5  # the alternative proximal tail joint: between caudals 4 and 5 [SA]


def alternative_distal_vertebra():
    """Halfway between the alternative proximal joint and the tail tip [SA]: the vertebra whose cranial end
    is nearest."""
    starts = caudal_starts()
    mid = 0.5 * (starts[ALT_PROXIMAL_VERTEBRA - 1] + L_TAIL)
    return min(range(ALT_PROXIMAL_VERTEBRA, N_CAUDALS), key=lambda i: abs(starts[i] - mid)) + 1


def fixed_joint_before(k):
    return "caudal_%02d_%02d" % (k - 1, k)


def variants():
    """{file name: content} of the sensitivity-run variants of [SA], as model edits (docs/model-edits.md)."""
    com = lambda sign, word: {
        "name": "%s-com" % word,
        "description": "Trunk and thorax COMs shifted %sly by 50 %% of their distance from the segment origin (hip "
                       "centre for the trunk, back joint for the thorax): Bishop et al. 2021's %s COM "
                       "sensitivity run" % (word, word),
        "model_edits": [{"edit": "shift_center_of_mass", "links": ["trunk", "thorax"], "fraction": 0.5 * sign,
                         "direction": [1, 0, 0]}]}
    k_d = alternative_distal_vertebra()
    tail = {
        "name": "distal-tail-joints",
        "description": "Bishop et al. 2021's alternative tail joints: the proximal tail joint between caudal "
                       "vertebrae 4 and 5 (caudals 1-4 join the trunk), the distal joint halfway between it and "
                       "the tip (before caudal %d)" % k_d,
        "model_edits": [{"edit": "move_joint_axes", "from": "tail_distal", "to": fixed_joint_before(k_d)},
                        {"edit": "move_joint_axes", "from": "tail_proximal",
                         "to": fixed_joint_before(ALT_PROXIMAL_VERTEBRA)}]}
    return {"cranial_com.json": com(1, "cranial"), "caudal_com.json": com(-1, "caudal"),
            "distal_tail_joints.json": tail}


def write_variants():
    import json
    os.makedirs(VARIANT_DIR, exist_ok=True)
    for name, content in variants().items():
        with open(os.path.join(VARIANT_DIR, name), "w") as out:
            out.write(json.dumps(content, indent=2) + "\n")
        print("wrote", os.path.relpath(os.path.join(VARIANT_DIR, name), ROOT))


def main(argv):
    return T.generator_main(argv, urdf, doc, print_report, URDF_PATH, DOC_PATH, then=write_variants)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
