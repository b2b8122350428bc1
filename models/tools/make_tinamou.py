#!/usr/bin/env python3
"""Writes predgait's tinamou model and its source table.

    python3 models/tools/make_tinamou.py [--fit-table FILE] [--report]

from the repository root writes models/tinamou/tinamou.urdf and
docs/models/tinamou.md. The model is a reconstruction of the elegant crested
tinamou (Eudromia elegans) of Bishop et al. 2021 (see SOURCES): every number
below carries the key of its source or says how it was derived. Edit this
script, not the generated files.

--fit-table FILE  the text output of `predgait fit-muscles` for the model; it
                  becomes the "Fit quality" section of the docs. Without it
                  the section already in docs/models/tinamou.md is kept.
--report          prints the per-muscle geometry check (moment arms at the
                  standing and mid-range postures, rigid-tendon fibre-length
                  range over random postures) instead of writing files.

Pure Python 3, standard library only. Units SI (m, kg, s, N, rad); degrees
appear only where a source gives them and are converted here.
"""
import math
import os
import random
import re
import sys

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
URDF_PATH = os.path.join(ROOT, "models", "tinamou", "tinamou.urdf")
DOC_PATH = os.path.join(ROOT, "docs", "models", "tinamou.md")

SOURCES = {
    "SA": "Bishop PJ, Falisse A, De Groote F, Hutchinson JR (2021) Predictive simulations of running gait "
          "reveal a critical dynamic role for the tail in bipedal dinosaur locomotion. Sci Adv 7:eabi7348 "
          "(the seed study: 545 g tinamou; head, neck, trunk and tail one body; 36 MTUs per leg; one contact "
          "sphere per digits segment, stiffness 150 000 N/m, dissipation 0.0387 s/m; no torque motors on the "
          "tinamou as far as found, see Torque motors)",
    "CB": "Bishop PJ, Michel KB, Falisse A, Cuff AR, Allen VR, De Groote F, Hutchinson JR (2021) Computational "
          "modelling of muscle fibre operating ranges in the hindlimb of a small ground bird (Eudromia "
          "elegans), with implications for modelling locomotion in extinct species. PLoS Comput Biol "
          "17:e1008843 (the tinamou model the seed study builds on: ~550 g, 26 DOF there (the seed study uses 18), "
          "36 MTUs per leg, one contact sphere "
          "on the digits segment, joint axes z flexion-extension / y ab-adduction / x long-axis rotation; "
          "fibre lengths 0.5-1.21 l_opt in walking and running). Its Table 2 (architecture) and body-segment "
          "tables were not available to this reconstruction; only its text and figure legends were",
    "IOB": "Bishop PJ, Falisse A, De Groote F, Hutchinson JR (2021) Predictive simulations of musculoskeletal "
           "function and jumping performance in a generalized bird. Integr Org Biol 3:obab006 (same model, "
           "36 actuators per leg)",
    "H15": "Hutchinson JR, Rankin JW, Rubenson J, Rosenbluth KH, Siston RA, Delp SL (2015) Musculoskeletal "
           "modelling of an ostrich (Struthio camelus) pelvic limb. PeerJ 3:e1001, Table 4 (the avian MTU set "
           "and each MTU's actions at hip, knee, ankle and MTP, used to place the paths and check the signs "
           "of the moment arms here)",
    "HEM": "Henry HT, Ellerby DJ, Marsh RL (2005) Performance of guinea fowl Numida meleagris during jumping "
           "requires storage and release of elastic energy. J Exp Biol 208:3293-3302, Table 1 (masses of the "
           "leg muscles of a ground bird, used for the relative sizes of the MTUs)",
    "S14": "Suzuki D, Chiba K, VanBuren CS, Ohashi T (2014) The appendicular anatomy of the elegant crested "
           "tinamou (Eudromia elegans). Bull Kitakyushu Mus Nat Hist Hum Hist Ser A 12:1-48 (Eudromia has no "
           "hallux, so the hallux muscles FHL and EHL are absent; their two specimens also lacked the "
           "iliofemoralis internus and the femoral head of tibialis cranialis, which earlier descriptions of "
           "tinamous report)",
    "K14": "Kambic RE, Roberts TJ, Gatesy SM (2014) Long-axis rotation: a missing degree of freedom in avian "
           "bipedal locomotion. J Exp Biol 217:2770-2782 (guineafowl XROMM: femoral long-axis rotation up to "
           "38 deg, hip abduction-adduction small)",
    "SF12": "Stoessel A, Fischer MS (2012) Comparative intralimb coordination in avian bipedal locomotion. "
            "J Exp Biol 215:4055-4069 (X-ray kinematics of Eudromia elegans: limb motion largely "
            "parasagittal, crouched limb)",
    "DG16": "De Groote F, Kinney AL, Rao AV, Fregly BJ (2016) Evaluation of direct collocation optimal control "
            "problem formulations for solving the muscle redundancy problem. Ann Biomed Eng 44:2922-2936 "
            "(muscle model: activation/deactivation time constants 0.015/0.060 s, v_max 10 l_opt/s, tendon "
            "stiffness 35, used unchanged by PredSim and by the seed study's framework)",
    "P": "Falisse A et al. (2019) J R Soc Interface 16:20190402 and its code PredSim: passive limit-torque "
         "parameters (after Anderson 1999) and joint damping 0.1 N m s/rad for a human, and the smooth-sphere "
         "contact friction values (static 0.8, dynamic 0.8, viscous 0.5, transition velocity 0.2 m/s, "
         "Simbody/OpenSim SmoothSphereHalfSpaceForce)",
    "Z": "Standard Hill-model practice (e.g. Zajac 1989; the seed study's framework): specific tension "
         "0.3 MPa, muscle density 1060 kg/m^3, PCSA = m cos(alpha) / (rho l_f), l_opt = fascicle length, "
         "l_ts from the mid-range MTU length",
    "R": "reconstructed here (assumption; the derivation is in the text); not a published tinamou measurement",
}

# ----------------------------------------------------------------- body
BODY_MASS = 0.545  # kg [SA]
G = 9.80665

# Segment (interarticular) lengths, m [R]. Not available from [CB]. A ~0.5 kg
# cursorial ground bird: guineafowl-like proportions (femur : tibiotarsus :
# tarsometatarsus ~ 0.28 : 0.46 : 0.27 of leg length) scaled geometrically to
# 545 g; [SF12] reports Eudromia's intralimb proportions close to those of
# other small ground birds. Digits: length of digit III (with claw) ~0.65 x TMT.
L_FEMUR = 0.057
L_TIBIO = 0.095
L_TMT = 0.055
L_DIGITS = 0.036

# Standing posture, segment angles below the horizontal in the sagittal plane
# [R]: a crouched avian stance ([SF12]: crouched limbs; knee ~90 deg,
# intertarsal ~115 deg), femur pointing cranioventrally, tibiotarsus
# caudoventrally, tarsometatarsus cranioventrally, digits flat on the ground.
STAND_FEMUR = math.radians(35.0)
STAND_TIBIO = math.radians(55.0)
STAND_TMT = math.radians(60.0)

HIP_HALF_WIDTH = 0.018   # m, half the distance between the acetabula [R]
PELVIS_PITCH = math.radians(10.0)  # synsacrum raised cranially by 10 deg in the standing pose [R]

# Contact sphere on the digits [SA] (stiffness, dissipation) and [P]
# (friction); radius and centre [R]: a 1 cm sphere under the middle of the
# digits, whose bottom is 7 mm below the MTP joint centre (the digital pads).
CONTACT = dict(radius=0.010, center=(0.015, 0.003, 0.0), stiffness=150000.0, dissipation=0.0387,
               static_friction=0.8, dynamic_friction=0.8, viscous_friction=0.5, transition_velocity=0.2)

# Segment masses as fractions of body mass, per leg [R]: thigh 6.1 %, shank
# 3.4 %, tarsometatarsus 0.9 %, digits 0.45 % (an assumed 10.8 % of body mass
# per leg, mostly in the thigh, chosen to hold the MTU masses below - 65 % of
# them on the thigh, 35 % on the shank, as in [HEM] - plus bone and skin).
MASS_FRACTION = {"femur": 0.061, "tibiotarsus": 0.034, "tarsometatarsus": 0.009, "digits": 0.0045}
# COM along the segment from the proximal joint (fraction of length) and radii
# of gyration about the COM (fractions of length; transverse, longitudinal)
# [R]: muscle bellies proximal on thigh and shank; a uniform rod has 0.289.
SEGMENT_SHAPE = {
    "femur": (0.42, 0.28, 0.16),
    "tibiotarsus": (0.33, 0.27, 0.09),
    "tarsometatarsus": (0.45, 0.29, 0.06),
}
# Pelvis body (head, neck, trunk and tail, [SA]): a solid ellipsoid trunk of
# semi-axes 0.075 x 0.045 x 0.042 m (x, y, z) plus head and neck as a 0.045 kg
# lump 0.095 m cranial and 0.045 m dorsal of the trunk centre [R]. The COM is
# placed so that the whole-body COM stands above the contact sphere centres
# (static balance in the standing pose), 0.010 m below the hip centres.
TRUNK_SEMI_AXES = (0.075, 0.045, 0.042)
HEAD_NECK_MASS = 0.045
HEAD_NECK_OFFSET = (0.095, 0.045)
TRUNK_COM_Y = -0.010

# ----------------------------------------------------------------- ranges (rad)
# Model coordinates are 0 in the standing pose. Positive: hip flexion
# (femur protraction), adduction, internal rotation; knee extension;
# intertarsal flexion ("dorsiflexion", the tarsometatarsus swings cranially
# towards the tibiotarsus); MTP extension (digits dorsiflexed). In included
# angles: knee 90 deg standing, intertarsal 115 deg, MTP 120 deg (dorsal).
DEG = math.pi / 180.0
RANGES = {
    "pelvis_tx": (-5.0, 5.0), "pelvis_ty": (0.05, 0.35), "pelvis_tz": (-0.2, 0.2),
    "pelvis_tilt": (-math.pi / 2, math.pi / 2), "pelvis_list": (-math.pi / 2, math.pi / 2),
    "pelvis_rotation": (-math.pi / 2, math.pi / 2),
    # femur from 100 deg below the horizontal (extended) to 15 deg above it [R]
    "hip_flexion": (-65.0 * DEG, 50.0 * DEG),
    # abduction 30 deg, adduction 20 deg [K14: small in vivo; ex vivo larger] [R]
    "hip_adduction": (-30.0 * DEG, 20.0 * DEG),
    # +-40 deg long-axis rotation [K14: up to 38 deg in vivo]
    "hip_rotation": (-40.0 * DEG, 40.0 * DEG),
    # knee included angle 40..150 deg [R]
    "knee_angle": (-50.0 * DEG, 60.0 * DEG),
    # intertarsal included angle 45..175 deg [R]
    "ankle_angle": (-60.0 * DEG, 70.0 * DEG),
    # MTP included angle 60..200 deg (digits curled in swing) [R]
    "mtp_angle": (-80.0 * DEG, 60.0 * DEG),
}

# Passive limit torques [P] scaled to the bird [R]: PredSim's gains (N m) times
# (M g h)_bird / (M g h)_human (h the standing hip height; human 70 kg, 0.876 m
# as in biped3d), PredSim's rates (1/rad) unchanged, and the angles where each
# side starts 10 % of the range inside the bounds.
# PredSim form: tau = k1 exp(k2 (q - th2)) + k3 exp(k4 (q - th1)).
PREDSIM_PASSIVE = {
    "hip_flexion": (-2.44, 5.05, 1.51, -21.88),
    "hip_adduction": (-0.03, 14.94, 0.03, -14.94),
    "hip_rotation": (-0.03, 14.94, 0.03, -14.94),
    "knee_angle": (-6.09, 33.94, 11.03, -11.33),
    "ankle_angle": (-2.03, 38.11, 0.18, -12.12),
    "mtp_angle": (-0.9, 14.87, 0.18, -70.08),
}
HUMAN_MASS, HUMAN_HIP_HEIGHT = 70.0, 0.876
HUMAN_DAMPING = 0.1  # N m s/rad [P]

# ----------------------------------------------------------------- muscles
SPECIFIC_TENSION = 0.3e6  # Pa [Z]
MUSCLE_DENSITY = 1060.0   # kg/m^3 [Z]
LEG_MUSCLE_FRACTION = 0.080  # one leg's MTU mass / body mass [R] (tinamous carry large flight muscles;
                             # guinea fowl legs [HEM] are relatively heavier)
TAU_ACT, TAU_DEACT, V_MAX = 0.015, 0.060, 10.0  # [DG16]

# Shared landmarks of the paths [R] (link frames: origin at the proximal joint
# centre, -y along the bone to the distal joint, x cranial, z lateral; pelvis
# points in the anatomical pelvis frame, see pelvis_point). Fixed via points
# stand in for the wrapping structures of [CB]'s model:
#  * the patella, fixed in the tibiotarsus 6.5 mm proximal of the knee centre
#    along the shaft (cranial of the femoral condyles when standing); the
#    knee extensors' tendons run over it to the cnemial crest;
#  * the tibial cartilage, caudal of the intertarsal joint, and the
#    hypotarsus at the proximal caudal tarsometatarsus, over which the
#    gastrocnemii and the digital flexors run;
#  * a plantar pad point of the digits just below the MTP joint, which keeps
#    the digital flexor tendons plantar of the MTP.
def PATELLA(z=0.0):
    return ("tibio", (0.0, 0.0065, z))


def CNEMIAL(z=0.0):
    return ("tibio", (0.007, -0.008, z))


def CARTILAGE(z=0.0):
    return ("tibio", (-0.0075, -0.093, z))


def HYPOTARSUS(z=0.0):
    return ("tmt", (-0.0075, -0.003, z))


def PLANTAR_TMT(z=0.0):
    return ("tmt", (-0.006, -0.049, z))


def PLANTAR_PAD(z=0.0):
    return ("digits", (-0.0006, -0.0065, z))


def RETINACULUM(z=0.0):  # extensor retinaculum / supratendinal bridge, cranial distal tibiotarsus
    return ("tibio", (0.005, -0.082, z))


# name, guinea-fowl mass equivalent (g) [HEM] (split or assumed where noted),
# fascicle length / mid-range MTU length [R], pennation at l_opt (deg) [R],
# expected moment-arm signs (checked by --report: hf/ha/hr hip flexion,
# adduction, internal rotation; k knee extension; a intertarsal flexion;
# m MTP extension), actions per [H15] and notes, path (right side).
MUSCLES = [
    # --- hip and knee (biarticular thigh muscles)
    ("IC", 21.90, 0.75, 0.0, "hf+ ha+ k+", "hip F, AD; knee E (strap muscle of the cranial thigh)",
     [("pelvis", (0.030, 0.016, 0.008)), ("femur", (0.008, -0.030, -0.002)), ("femur", (0.0065, -0.045, -0.003)),
      PATELLA(-0.002), ("tibio", (0.006, -0.007, -0.004))]),
    ("ILPR", 7.75, 0.65, 0.0, "ha- k+", "hip F/E, AB; knee E",
     [("pelvis", (0.024, 0.016, 0.023)), ("femur", (0.006, -0.028, 0.010)), ("femur", (0.0065, -0.045, 0.005)),
      PATELLA(0.001), CNEMIAL(0.002)]),
    ("ILPO", 37.40, 0.60, 5.0, "hf- ha- k+", "hip E, AB; knee E",
     [("pelvis", (-0.026, 0.015, 0.021)), ("femur", (-0.006, -0.008, 0.010)), ("femur", (0.003, -0.042, 0.008)),
      PATELLA(0.002), CNEMIAL(0.002)]),
    ("AMB", 3.00, 0.35, 5.0, "ha+ k+", "hip F/E, AD; knee E (mass assumed: not in [HEM])",
     [("pelvis", (0.012, -0.005, 0.014)), ("femur", (0.005, -0.025, -0.005)), ("femur", (0.0065, -0.045, -0.002)),
      PATELLA(0.000), ("tibio", (0.006, -0.008, 0.004))]),
    ("ILFB", 28.43, 0.50, 5.0, "hf- ha- k-", "hip E, AB; knee F (mass: [HEM] total less the listed muscles)",
     [("pelvis", (-0.032, 0.015, 0.020)), ("femur", (-0.010, -0.015, 0.009)), ("femur", (-0.006, -0.040, 0.008)),
      ("tibio", (-0.004, -0.018, 0.005))]),
    ("FCLP", 27.14, 0.65, 0.0, "hf- k-", "hip E, AB; knee F",
     [("pelvis", (-0.050, 0.006, 0.016)), ("femur", (-0.010, -0.030, 0.004)), ("tibio", (-0.006, -0.018, -0.003))]),
    ("FCM", 2.67, 0.65, 0.0, "hf- k-", "hip E; knee F",
     [("pelvis", (-0.046, -0.006, 0.012)), ("femur", (-0.009, -0.030, -0.003)), ("tibio", (-0.005, -0.016, -0.004))]),
    # --- knee only
    ("FMTL", 16.00, 0.30, 20.0, "k+", "knee E ([HEM] femorotibialis 'medialis and externus' 28.42 g split "
                                      "16.00/12.42 with FMTI)",
     [("femur", (0.003, -0.015, 0.005)), ("femur", (0.0065, -0.045, 0.003)), PATELLA(0.002), CNEMIAL(0.001)]),
    ("FMTI", 12.42, 0.30, 20.0, "k+", "knee E (see FMTL)",
     [("femur", (0.004, -0.012, 0.000)), ("femur", (0.0065, -0.045, 0.000)), PATELLA(0.000), CNEMIAL(0.000)]),
    ("FMTM", 4.85, 0.30, 20.0, "k+", "knee E ([HEM] femorotibialis internus)",
     [("femur", (0.002, -0.020, -0.004)), ("femur", (0.006, -0.045, -0.003)), PATELLA(-0.002),
      ("tibio", (0.006, -0.008, -0.003))]),
    ("FCLA", 5.72, 0.70, 10.0, "k-", "knee F (joins the FCLP tendon)",
     [("femur", (-0.006, -0.030, 0.004)), ("tibio", (-0.006, -0.018, -0.003))]),
    # --- hip only
    ("ITCa", 9.50, 0.50, 20.0, "hr+", "hip F/E, internal rotation ([HEM] iliotrochantericus caudalis 17.30 g "
                                      "split 55/45 into a cranial and a caudal part)",
     [("pelvis", (0.034, 0.006, 0.013)), ("femur", (0.003, -0.001, 0.006))]),
    ("ITCp", 7.80, 0.50, 20.0, "hr+", "hip F/E, internal rotation (see ITCa)",
     [("pelvis", (0.020, 0.011, 0.015)), ("femur", (0.002, 0.000, 0.006))]),
    ("ITCr", 4.84, 0.60, 15.0, "hr+", "hip F/E, internal rotation",
     [("pelvis", (0.022, -0.003, 0.013)), ("femur", (0.004, -0.004, 0.004))]),
    ("ITM", 0.74, 0.75, 15.0, "hr+", "hip F/E, internal rotation",
     [("pelvis", (0.016, 0.002, 0.015)), ("femur", (0.003, -0.005, 0.005))]),
    ("IFE", 2.00, 0.60, 10.0, "ha-", "hip AB (mass assumed: not in [HEM])",
     [("pelvis", (0.002, 0.016, 0.015)), ("femur", (0.000, 0.000, 0.006))]),
    ("IFI", 1.00, 0.80, 5.0, "ha+", "hip AD, F/E small ([H15]: F; mass assumed: not in [HEM]; absent in "
                                    "[S14]'s specimens)",
     [("pelvis", (0.010, -0.012, 0.012)), ("femur", (0.001, -0.034, -0.004))]),
    ("ISF", 4.00, 0.50, 15.0, "hr-", "hip external rotation, AB (mass assumed: not in [HEM])",
     [("pelvis", (-0.032, -0.004, 0.014)), ("femur", (-0.003, -0.004, 0.005))]),
    ("OM", 7.07, 0.40, 25.0, "hr-", "hip external rotation (path through the obturator foramen)",
     [("pelvis", (-0.032, -0.010, 0.006)), ("pelvis", (-0.008, -0.005, 0.016)), ("femur", (-0.002, 0.000, 0.005))]),
    ("PIFML", 10.57, 0.60, 10.0, "hf- ha+", "hip E, AD ([HEM] puboischiofemoralis lateralis + medialis)",
     [("pelvis", (-0.030, -0.015, 0.011)), ("femur", (-0.004, -0.020, -0.001))]),
    ("CFC", 2.32, 0.70, 0.0, "hf-", "hip E (from the tail)",
     [("pelvis", (-0.066, 0.006, 0.006)), ("femur", (-0.004, -0.012, 0.001))]),
    ("CFP", 3.95, 0.60, 5.0, "hf-", "hip E",
     [("pelvis", (-0.046, 0.002, 0.013)), ("femur", (-0.004, -0.014, 0.001))]),
    # --- knee and ankle
    ("GL", 20.51, 0.13, 22.0, "k- a-", "knee F; ankle E",
     [("femur", (-0.001, -0.051, 0.006)), ("tibio", (-0.001, -0.006, 0.004)), ("tibio", (-0.007, -0.030, 0.004)), CARTILAGE(0.001), HYPOTARSUS(0.000)]),
    ("GIM", 3.90, 0.15, 20.0, "k- a-", "knee F; ankle E",
     [("femur", (-0.001, -0.051, -0.001)), ("tibio", (-0.001, -0.006, 0.000)), ("tibio", (-0.007, -0.030, 0.000)), CARTILAGE(0.000), HYPOTARSUS(0.000)]),
    ("TCf", 4.60, 0.15, 15.0, "a+", "knee ~0; ankle F ([HEM] tibialis cranialis 15.30 g split 30/70 with TCt; "
                                    "absent in [S14]'s specimens)",
     [("femur", (0.003, -0.054, 0.004)), ("tibio", (0.005, -0.020, 0.002)), RETINACULUM(0.000),
      ("tmt", (0.004, -0.012, 0.000))]),
    # --- ankle only
    ("GM", 21.77, 0.13, 22.0, "a-", "ankle E",
     [("tibio", (-0.004, -0.008, -0.005)), ("tibio", (-0.007, -0.030, -0.003)), CARTILAGE(-0.001),
      HYPOTARSUS(0.000)]),
    ("TCt", 10.70, 0.20, 15.0, "a+", "ankle F (see TCf)",
     [("tibio", (0.006, -0.010, 0.001)), RETINACULUM(0.000), ("tmt", (0.004, -0.012, 0.000))]),
    ("FB", 1.84, 0.20, 15.0, "a-", "ankle E ([HEM] 'FDL and peroneus brevis' 8.34 g split 6.50/1.84 with FDL)",
     [("tibio", (0.000, -0.040, 0.005)), CARTILAGE(0.005), ("tmt", (-0.0075, -0.003, 0.004))]),
    # --- ankle and MTP
    ("FL", 15.40, 0.10, 20.0, "a- m-", "ankle E; MTP F (its tendon joins the digital flexor tendon)",
     [("tibio", (0.004, -0.008, 0.005)), ("tibio", (-0.004, -0.060, 0.004)), CARTILAGE(0.003), HYPOTARSUS(0.002),
      PLANTAR_TMT(0.001), PLANTAR_PAD(0.000), ("digits", (0.012, -0.005, 0.000))]),
    ("FDL", 6.50, 0.08, 25.0, "a- m-", "ankle E; MTP F (see FB)",
     [("tibio", (-0.003, -0.020, 0.002)), CARTILAGE(0.000), HYPOTARSUS(0.000), PLANTAR_TMT(0.000),
      PLANTAR_PAD(0.000), ("digits", (0.024, -0.005, 0.000))]),
    ("EDL", 4.11, 0.10, 20.0, "a+ m+", "ankle F; MTP E",
     [("tibio", (0.004, -0.015, 0.000)), RETINACULUM(0.000), ("tmt", (0.004, -0.014, 0.000)),
      ("tmt", (0.003, -0.050, 0.000)), ("digits", (0.012, 0.003, 0.000))]),
    # --- knee, ankle and MTP (digital flexors from the distal femur)
    ("FPP2", 3.88, 0.07, 25.0, "k- a- m-", "knee F; ankle E; MTP F ([HEM] 'other digital flexors' 15.38 g "
                                           "split FPP2 3.88 / FPP3 5.50 / FP4 6.00)",
     [("femur", (-0.001, -0.051, 0.001)), ("tibio", (-0.001, -0.006, 0.001)), ("tibio", (-0.007, -0.030, 0.001)), CARTILAGE(0.000), HYPOTARSUS(-0.001),
      PLANTAR_TMT(-0.001), PLANTAR_PAD(-0.002), ("digits", (0.016, -0.005, -0.004))]),
    ("FPP3", 5.50, 0.07, 25.0, "k- a- m-", "knee F; ankle E; MTP F (see FPP2)",
     [("femur", (-0.001, -0.051, 0.003)), ("tibio", (-0.001, -0.006, 0.002)), ("tibio", (-0.007, -0.030, 0.002)), CARTILAGE(0.001), HYPOTARSUS(0.001),
      PLANTAR_TMT(0.000), PLANTAR_PAD(0.000), ("digits", (0.018, -0.005, 0.000))]),
    ("FP2", 1.62, 0.08, 25.0, "k- a- m-", "knee F; ankle E; MTP F ([HEM] superficial digital flexor II)",
     [("femur", (-0.001, -0.051, -0.002)), ("tibio", (-0.001, -0.006, -0.001)), ("tibio", (-0.007, -0.030, -0.001)), CARTILAGE(-0.001),
      HYPOTARSUS(-0.001), PLANTAR_TMT(-0.002), PLANTAR_PAD(-0.003), ("digits", (0.010, -0.005, -0.005))]),
    ("FP3", 5.59, 0.08, 25.0, "k- a- m-", "knee F; ankle E; MTP F ([HEM] superficial digital flexor III)",
     [("femur", (-0.001, -0.051, 0.000)), ("tibio", (-0.001, -0.006, 0.000)), ("tibio", (-0.007, -0.030, 0.000)), CARTILAGE(0.000), HYPOTARSUS(0.000),
      PLANTAR_TMT(0.000), PLANTAR_PAD(0.000), ("digits", (0.012, -0.005, 0.000))]),
    ("FP4", 6.00, 0.08, 25.0, "k- a- m-", "knee F; ankle E; MTP F (see FPP2)",
     [("femur", (-0.001, -0.051, 0.004)), ("tibio", (-0.001, -0.006, 0.003)), ("tibio", (-0.007, -0.030, 0.003)), CARTILAGE(0.002), HYPOTARSUS(0.002),
      PLANTAR_TMT(0.002), PLANTAR_PAD(0.003), ("digits", (0.010, -0.005, 0.005))]),
]

LINK = {"pelvis": "pelvis", "femur": "femur", "tibio": "tibiotarsus", "tmt": "tarsometatarsus",
        "digits": "digits"}
SIDES = ("r", "l")

# ----------------------------------------------------------------- small vector algebra


import skeleton  # noqa: E402
from vec3 import (add, f, matvec, mirror, mirror_axis, rot, scale,  # noqa: E402
                  sub, transpose, v3)


# ----------------------------------------------------------------- skeleton


def pelvis_point(p):
    """A pelvis landmark given in the anatomical pelvis frame (hip-centre midpoint, synsacrum along x) in
    the pelvis link frame of the standing pose: pitched up cranially by PELVIS_PITCH."""
    return matvec(rot((0, 0, 1), PELVIS_PITCH), p)


# Joint frame pitches (rotation about z of each link frame relative to its
# parent) that put each bone along its link's -y axis in the standing pose.
PHI_FEMUR = math.pi / 2 - STAND_FEMUR            # femur long axis from vertical, cranially
PSI_TIBIO = -(math.pi / 2 - STAND_TIBIO)         # tibiotarsus from vertical, caudally
PSI_TMT = math.pi / 2 - STAND_TMT                # tarsometatarsus from vertical, cranially
PHI_KNEE = PSI_TIBIO - PHI_FEMUR
PHI_ANKLE = PSI_TMT - PSI_TIBIO
PHI_MTP = -PSI_TMT                               # digits frame level with the ground when standing

# The tree: link, parent, joint name, origin xyz, origin rpy, axes [(kind, axis, coordinate)].


def joints(side):
    s = 1.0 if side == "r" else -1.0
    ax = (lambda a: a) if side == "r" else mirror_axis
    return [
        ("femur_" + side, "pelvis", "hip_" + side, (0.0, 0.0, s * HIP_HALF_WIDTH), (0.0, 0.0, PHI_FEMUR),
         [("rotation", ax((0, 0, 1)), "hip_flexion_" + side), ("rotation", ax((1, 0, 0)), "hip_adduction_" + side),
          ("rotation", ax((0, 1, 0)), "hip_rotation_" + side)]),
        ("tibiotarsus_" + side, "femur_" + side, "knee_angle_" + side, (0.0, -L_FEMUR, 0.0), (0.0, 0.0, PHI_KNEE),
         [("rotation", ax((0, 0, 1)), "knee_angle_" + side)]),
        ("tarsometatarsus_" + side, "tibiotarsus_" + side, "ankle_angle_" + side, (0.0, -L_TIBIO, 0.0),
         (0.0, 0.0, PHI_ANKLE), [("rotation", ax((0, 0, 1)), "ankle_angle_" + side)]),
        ("digits_" + side, "tarsometatarsus_" + side, "mtp_angle_" + side, (0.0, -L_TMT, 0.0), (0.0, 0.0, PHI_MTP),
         [("rotation", ax((0, 0, 1)), "mtp_angle_" + side)]),
    ]


PELVIS_AXES = [("translation", (1, 0, 0), "pelvis_tx"), ("translation", (0, 1, 0), "pelvis_ty"),
               ("translation", (0, 0, 1), "pelvis_tz"), ("rotation", (0, 0, 1), "pelvis_tilt"),
               ("rotation", (1, 0, 0), "pelvis_list"), ("rotation", (0, 1, 0), "pelvis_rotation")]


def all_joints():
    out = [("pelvis", "ground", "ground_pelvis", (0.0, 0.0, 0.0), (0.0, 0.0, 0.0), PELVIS_AXES)]
    for side in SIDES:
        out += joints(side)
    return out


def coordinate_names():
    return [a[2] for j in all_joints() for a in j[5]]


def kind_of(coord):
    for suffix in ("_r", "_l"):
        if coord.endswith(suffix):
            return coord[:-2]
    return coord


def link_poses(q):
    """Link frames in ground, {link: (R, p)}, for a coordinate dict q (missing coordinates 0)."""
    return skeleton.link_poses(all_joints(), q)


to_ground = skeleton.to_ground


# ----------------------------------------------------------------- segments


class Segment:
    def __init__(self, mass, com, inertia):
        self.mass, self.com, self.inertia = mass, com, inertia  # inertia: 3x3 about the COM, link axes


def limb_segments():
    segs = {}
    for name, L in (("femur", L_FEMUR), ("tibiotarsus", L_TIBIO), ("tarsometatarsus", L_TMT)):
        m = BODY_MASS * MASS_FRACTION[name]
        c, rt, rl = SEGMENT_SHAPE[name]
        It, Il = m * (rt * L) ** 2, m * (rl * L) ** 2
        segs[name] = Segment(m, (0.0, -c * L, 0.0), ((It, 0, 0), (0, Il, 0), (0, 0, It)))
    m = BODY_MASS * MASS_FRACTION["digits"]
    # Digits: a flat rod along x (the digits' link frame is level when standing), COM 0.4 L from the MTP [R].
    It, Il = m * (0.29 * L_DIGITS) ** 2, m * (0.10 * L_DIGITS) ** 2
    segs["digits"] = Segment(m, (0.4 * L_DIGITS, -0.002, 0.0), ((Il, 0, 0), (0, It, 0), (0, 0, It)))
    return segs


def contact_center_ground(poses, side):
    c = CONTACT["center"] if side == "r" else mirror(CONTACT["center"])
    return to_ground(poses, "digits_" + side, c)


def standing_height():
    """pelvis_ty that puts the spheres' lowest points on y = 0 with every other coordinate 0."""
    poses = link_poses({})
    c = contact_center_ground(poses, "r")
    return CONTACT["radius"] - c[1]


def pelvis_segment():
    """Pelvis (head, neck, trunk, tail) mass, COM and inertia; COM x from static balance."""
    legs = limb_segments()
    m_legs = 2 * sum(s.mass for s in legs.values())
    m_p = BODY_MASS - m_legs
    poses = link_poses({})
    moment_x = 0.0
    for side in SIDES:
        for key, seg in legs.items():
            com = seg.com if side == "r" else mirror(seg.com)
            moment_x += seg.mass * to_ground(poses, key + "_" + side, com)[0]
    x_contact = contact_center_ground(poses, "r")[0]
    x_p = (BODY_MASS * x_contact - moment_x) / m_p
    com = (x_p, TRUNK_COM_Y, 0.0)
    # Trunk ellipsoid + head/neck lump, placed so that their joint COM is `com`.
    m_h = HEAD_NECK_MASS
    m_t = m_p - m_h
    off = (HEAD_NECK_OFFSET[0], HEAD_NECK_OFFSET[1], 0.0)
    c_t = sub(com, scale(off, m_h / m_p))
    c_h = add(c_t, off)
    a, b, c = TRUNK_SEMI_AXES
    I = [[m_t * (b * b + c * c) / 5.0, 0.0, 0.0], [0.0, m_t * (a * a + c * c) / 5.0, 0.0],
         [0.0, 0.0, m_t * (a * a + b * b) / 5.0]]
    r_h = 0.02  # the lump as a 2 cm sphere
    for i in range(3):
        I[i][i] += 0.4 * m_h * r_h * r_h
    for mass, pt in ((m_t, c_t), (m_h, c_h)):
        d = sub(pt, com)
        dd = sum(x * x for x in d)
        for i in range(3):
            for j in range(3):
                I[i][j] += mass * ((dd if i == j else 0.0) - d[i] * d[j])
    return Segment(m_p, com, tuple(tuple(r) for r in I)), x_contact


def whole_body_com(q):
    poses = link_poses(q)
    pel, _ = pelvis_segment()
    tot = scale(to_ground(poses, "pelvis", pel.com), pel.mass)
    for side in SIDES:
        for key, seg in limb_segments().items():
            com = seg.com if side == "r" else mirror(seg.com)
            tot = add(tot, scale(to_ground(poses, key + "_" + side, com), seg.mass))
    return scale(tot, 1.0 / BODY_MASS)


# ----------------------------------------------------------------- muscles


def muscle_points(entry, side):
    pts = []
    for link, p in entry[6]:
        if link == "pelvis":
            p = pelvis_point(p)
            name = "pelvis"
        else:
            name = LINK[link] + "_" + side
        pts.append((name, p if side == "r" else mirror(p)))
    return pts


def spanned(entry, side="r"):
    """Coordinates between the path's links (the tree path between consecutive points' links)."""
    return skeleton.spanned(all_joints(), [l for l, _ in muscle_points(entry, side)])


def mtu_length(entry, side, q):
    return skeleton.path_length(all_joints(), muscle_points(entry, side), q)


def mid_range(coords):
    return {c: 0.5 * sum(RANGES[kind_of(c)]) for c in coords}


def moment_arms(entry, side, q, coords, h=1e-6):
    return skeleton.moment_arms(all_joints(), muscle_points(entry, side), q, coords, h)


class Mtu:
    """Derived Hill-type parameters of one MTU (right side)."""

    def __init__(self, entry):
        self.entry = entry
        self.name, mass_eq, self.fibre_ratio, pen_deg, self.expected, self.note, _ = entry
        self.mass_eq = mass_eq
        self.mass = mass_eq * MASS_SCALE
        self.coords = spanned(entry)
        self.l_mid = mtu_length(entry, "r", mid_range(self.coords))
        self.l_opt = self.fibre_ratio * self.l_mid
        self.alpha = pen_deg * DEG
        self.pcsa = self.mass * math.cos(self.alpha) / (MUSCLE_DENSITY * self.l_opt)
        self.f_max = SPECIFIC_TENSION * self.pcsa
        self.l_ts = self.l_mid - self.l_opt * math.cos(self.alpha)

    def fibre_length(self, l_mtu):
        """Rigid-tendon normalised fibre length."""
        along = l_mtu - self.l_ts
        return math.sqrt(along * along + (self.l_opt * math.sin(self.alpha)) ** 2) / self.l_opt


MASS_SCALE = BODY_MASS * LEG_MUSCLE_FRACTION / sum(m[1] for m in MUSCLES)  # kg of tinamou MTU per guinea-fowl g


def mtus():
    return [Mtu(e) for e in MUSCLES]


# ----------------------------------------------------------------- passive torques


def passive_scale():
    torque = (BODY_MASS * standing_height()) / (HUMAN_MASS * HUMAN_HIP_HEIGHT)
    time = math.sqrt(standing_height() / HUMAN_HIP_HEIGHT)
    return torque, time


def limit_torque(kind):
    k1, k2, k3, k4 = PREDSIM_PASSIVE[kind]
    lo, hi = RANGES[kind]
    s, _ = passive_scale()
    margin = 0.1 * (hi - lo)
    return dict(lower_angle=lo + margin, upper_angle=hi - margin, lower_gain=k3 * s, lower_rate=-k4,
                upper_gain=-k1 * s, upper_rate=k2)


def joint_damping():
    s_tau, s_t = passive_scale()
    return HUMAN_DAMPING * s_tau * s_t


# ----------------------------------------------------------------- geometry check

SIGN_KEYS = {"hf": "hip_flexion", "ha": "hip_adduction", "hr": "hip_rotation", "k": "knee_angle",
             "a": "ankle_angle", "m": "mtp_angle"}


def expected_signs(m):
    out = {}
    for tok in m.expected.split():
        out[SIGN_KEYS[tok[:-1]] + "_r"] = 1 if tok[-1] == "+" else -1
    return out


def random_postures(coords, n, seed=1, central=1.0):
    """Uniform random postures; central < 1 keeps to that middle share of each range."""
    rng = random.Random(seed)
    out = []
    for _ in range(n):
        q = {}
        for c in coords:
            lo, hi = RANGES[kind_of(c)]
            mid, half = 0.5 * (lo + hi), 0.5 * central * (hi - lo)
            q[c] = rng.uniform(mid - half, mid + half)
        out.append(q)
    return out


def geometry_check(samples=400):
    """Per MTU: moment arms (mm) at the standing (0) and mid-range postures, the share of random postures
    in which each expected action has the expected sign, and the rigid-tendon fibre-length range."""
    rows = []
    for m in mtus():
        exp = expected_signs(m)
        stand = moment_arms(m.entry, "r", {}, m.coords)
        mid = moment_arms(m.entry, "r", mid_range(m.coords), m.coords)
        post = random_postures(m.coords, samples)
        core = random_postures(m.coords, samples, seed=2, central=0.8)
        share = {}
        for c, sgn in exp.items():
            good = sum(1 for q in core if sgn * moment_arms(m.entry, "r", q, [c])[c] > 0)
            share[c] = good / samples
        lf = [m.fibre_length(mtu_length(m.entry, "r", q)) for q in post]
        lf_stand = m.fibre_length(mtu_length(m.entry, "r", {}))
        rows.append((m, stand, mid, share, min(lf), max(lf), lf_stand))
    return rows


def print_report():
    pel, xc = pelvis_segment()
    print("standing hip height %.4f m; pelvis COM %s; contact x %.4f" % (standing_height(), v3(pel.com), xc))
    print("whole-body COM at standing: %s" % v3(whole_body_com({"pelvis_ty": standing_height()})))
    short = {"hip_flexion_r": "hf", "hip_adduction_r": "ha", "hip_rotation_r": "hr", "knee_angle_r": "k",
             "ankle_angle_r": "a", "mtp_angle_r": "m"}
    bad = 0
    for m, stand, mid, share, lo, hi, ls in geometry_check():
        arms = " ".join("%s%+5.1f/%+5.1f" % (short[c], 1e3 * stand[c], 1e3 * mid[c]) for c in m.coords)
        sh = " ".join("%s:%3.0f%%" % (short[c], 100 * v) for c, v in share.items())
        flag = ""
        exp = expected_signs(m)
        if any(exp[c] * stand[c] <= 0 for c in exp) or any(v < 0.85 for v in share.values()):
            flag = "  <-- CHECK"
            bad += 1
        print("%-6s F %6.1f N l_opt %5.1f l_ts %6.1f mm | %s | %s | lf %.2f-%.2f stand %.2f%s"
              % (m.name, m.f_max, 1e3 * m.l_opt, 1e3 * m.l_ts, arms, sh, lo, hi, ls, flag))
    print("%d MTU(s) flagged" % bad)


# ----------------------------------------------------------------- URDF writer

NS = "https://predgait.org/model-format/1"


def inertia_attrs(I):
    return 'ixx="%s" ixy="%s" ixz="%s" iyy="%s" iyz="%s" izz="%s"' % (
        f(I[0][0]), f(I[0][1]), f(I[0][2]), f(I[1][1]), f(I[1][2]), f(I[2][2]))


def sided_inertia(I, side):
    """Mirror z -> -z: I' = M I M flips the signs of the xz and yz products."""
    if side == "r":
        return I
    M = (1.0, 1.0, -1.0)
    return tuple(tuple(I[i][j] * M[i] * M[j] for j in range(3)) for i in range(3))


def link_xml(name, seg, note):
    return ["  <!-- %s -->" % note, '  <link name="%s">' % name, "    <inertial>",
            '      <origin xyz="%s" rpy="0 0 0"/>' % v3(seg.com), '      <mass value="%s"/>' % f(seg.mass),
            "      <inertia %s/>" % inertia_attrs(seg.inertia), "    </inertial>", "  </link>"]


def coordinate_xml(name):
    kind = kind_of(name)
    lo, hi = RANGES[kind]
    attrs = 'name="%s" lower="%s" upper="%s"' % (name, f(lo), f(hi))
    if name == "pelvis_ty":
        attrs += ' default="%s"' % f(standing_height())
    if kind.startswith("pelvis"):
        return ["  <predgait:coordinate %s/>" % attrs]
    attrs += ' damping="%s"' % f(joint_damping())
    lt = limit_torque(kind)
    return ["  <predgait:coordinate %s>" % attrs,
            "    <predgait:limit_torque %s/>" % " ".join('%s="%s"' % (k, f(lt[k])) for k in (
                "lower_angle", "upper_angle", "lower_gain", "lower_rate", "upper_gain", "upper_rate")),
            "  </predgait:coordinate>"]


def urdf():
    segs = limb_segments()
    pel, _ = pelvis_segment()
    out = ['<?xml version="1.0"?>',
           "<!-- Elegant crested tinamou (Eudromia elegans), 545 g: a reconstruction of the model of Bishop et al.",
           "     2021 (Sci Adv 7:eabi7348; PLoS Comput Biol 17:e1008843). Generated by models/tools/make_tinamou.py;",
           "     every number and its source is listed in docs/models/tinamou.md. Edit the script, not this file. -->",
           '<robot name="tinamou" xmlns:predgait="%s">' % NS,
           '  <predgait:gravity xyz="0 -%s 0"/>' % f(G),
           '  <predgait:ground_plane height="0"/>',
           '  <link name="ground"/>']
    out += link_xml("pelvis", pel, "head, neck, trunk and tail as one body; origin midway between the hip centres, "
                                   "axes level with the ground in the standing pose")
    out += ['  <joint name="ground_pelvis" type="floating">', '    <parent link="ground"/>', '    <child link="pelvis"/>']
    for kind, axis, c in PELVIS_AXES:
        out.append('    <predgait:axis type="%s" xyz="%s" coordinate="%s"/>' % (kind, v3(axis), c))
    out.append("  </joint>")
    for side in SIDES:
        for link, parent, jname, xyz, rpy, axes in joints(side):
            key = link[:-2]
            seg = segs[key]
            com = seg.com if side == "r" else mirror(seg.com)
            out += link_xml(link, Segment(seg.mass, com, sided_inertia(seg.inertia, side)),
                            "%s: link frame at the proximal joint centre, -y along the bone" % key
                            if key != "digits" else "digits (pes): link frame at the MTP joint centre, x along the "
                                                    "digits, level with the ground in the standing pose")
            o_rpy = rpy if side == "r" else (-rpy[0], -rpy[1], rpy[2])
            if len(axes) > 1:
                out += ['  <joint name="%s" type="floating">' % jname, '    <parent link="%s"/>' % parent,
                        '    <child link="%s"/>' % link, '    <origin xyz="%s" rpy="%s"/>' % (v3(xyz), v3(o_rpy))]
                for kind, axis, c in axes:
                    out.append('    <predgait:axis type="%s" xyz="%s" coordinate="%s"/>' % (kind, v3(axis), c))
                out.append("  </joint>")
            else:
                kind, axis, c = axes[0]
                lo, hi = RANGES[kind_of(c)]
                out += ['  <joint name="%s" type="revolute">' % jname, '    <parent link="%s"/>' % parent,
                        '    <child link="%s"/>' % link, '    <origin xyz="%s" rpy="%s"/>' % (v3(xyz), v3(o_rpy)),
                        '    <axis xyz="%s"/>' % v3(axis),
                        '    <limit lower="%s" upper="%s" effort="0" velocity="0"/>' % (f(lo), f(hi)),
                        '    <dynamics damping="%s"/>' % f(joint_damping()), "  </joint>"]
    out.append("  <!-- Coordinates: 0 is the standing pose; ranges, damping and passive limit torques: see the docs -->")
    for c in coordinate_names():
        out += coordinate_xml(c)
    out.append("  <!-- 36 MTUs per leg; Hill-type parameters from mass, fascicle length and pennation (see the docs) -->")
    for side in SIDES:
        for m in mtus():
            out.append('  <predgait:muscle name="%s_%s" f_max="%s" l_opt="%s" l_ts="%s" alpha_opt="%s" v_max="%s" '
                       'tau_act="%s" tau_deact="%s">' % (m.name, side, f(m.f_max), f(m.l_opt), f(m.l_ts), f(m.alpha),
                                                          f(V_MAX), f(TAU_ACT), f(TAU_DEACT)))
            for link, p in muscle_points(m.entry, side):
                out.append('    <predgait:point link="%s" xyz="%s"/>' % (link, v3(p)))
            out.append("  </predgait:muscle>")
    out.append("  <!-- One contact sphere per digits segment [SA]; no torque motors (the seed study's tinamou has none) -->")
    for side in SIDES:
        c = CONTACT["center"] if side == "r" else mirror(CONTACT["center"])
        out.append('  <predgait:contact name="contact_%s" link="digits_%s" xyz="%s" radius="%s" stiffness="%s" '
                   'dissipation="%s" static_friction="%s" dynamic_friction="%s" viscous_friction="%s" '
                   'transition_velocity="%s"/>' % (side, side, v3(c), f(CONTACT["radius"]), f(CONTACT["stiffness"]),
                                                   f(CONTACT["dissipation"]), f(CONTACT["static_friction"]),
                                                   f(CONTACT["dynamic_friction"]), f(CONTACT["viscous_friction"]),
                                                   f(CONTACT["transition_velocity"])))
    out.append("</robot>")
    return "\n".join(out) + "\n"


# ----------------------------------------------------------------- docs

FIT_BEGIN, FIT_END = "<!-- fit-table:begin -->", "<!-- fit-table:end -->"


def md_table(header, rows):
    out = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    for r in rows:
        out.append("| " + " | ".join(str(x) for x in r) + " |")
    return "\n".join(out)


def deg(x):
    return "%.1f" % (x / DEG)


def short_coord(c):
    return {"hip_flexion": "hip flex", "hip_adduction": "hip add", "hip_rotation": "hip rot", "knee_angle": "knee",
            "ankle_angle": "ankle", "mtp_angle": "MTP"}[kind_of(c)]


def existing_fit_section():
    if not os.path.exists(DOC_PATH):
        return None
    text = open(DOC_PATH).read()
    if FIT_BEGIN in text and FIT_END in text:
        return text[text.index(FIT_BEGIN) + len(FIT_BEGIN):text.index(FIT_END)].strip("\n")
    return None


def fit_section(fit_table_file):
    if fit_table_file:
        raw = open(fit_table_file).read().rstrip("\n")
        return "```\n" + raw + "\n```"
    old = existing_fit_section()
    return old if old else "(not yet fitted: run `predgait fit-muscles models/tinamou/tinamou.urdf` and pass its output " \
                           "to this script with --fit-table)"


def doc(fit_table_file=None):
    segs = limb_segments()
    pel, x_contact = pelvis_segment()
    h = standing_height()
    L = []
    a = L.append
    a("# tinamou: numbers and sources")
    a("")
    a("Generated by `models/tools/make_tinamou.py` together with `models/tinamou/tinamou.urdf`; edit the script "
      "and re-run it (`python3 models/tools/make_tinamou.py --fit-table FILE`), never the generated files. "
      "`--report` prints the geometry check of the muscle paths.")
    a("")
    a("A 3D musculoskeletal model of the elegant crested tinamou (*Eudromia elegans*) for predgait, standing in for "
      "the model of the seed study [SA], which is the model of [CB]. That model's files and its tables of segment "
      "properties and muscle architecture were not available, so this is a **reconstruction**: the topology, body "
      "mass, MTU set, contact law and the modelling conventions follow [SA]/[CB]; the segment dimensions, masses, "
      "inertias, joint ranges, attachment points and muscle architecture are reasoned estimates for a 545 g ground "
      "bird, each marked [R] with its derivation. Treat every [R] number as a modelling assumption, not a "
      "measurement.")
    a("")
    a("## Sources")
    a("")
    for key in ("SA", "CB", "IOB", "H15", "HEM", "S14", "K14", "SF12", "DG16", "P", "Z", "R"):
        a("* **[%s]** %s." % (key, SOURCES[key]))
    a("")
    a("## Conventions")
    a("")
    a("* Ground: x forward, y up, z to the animal's right; SI units, angles in rad (degrees in brackets).")
    a("* Every limb link frame has its origin at the joint centre proximal to it, -y along the bone to the distal "
      "joint centre, x cranial (dorsal on the tarsometatarsus), z lateral on the right side. The digits frame has "
      "x along the digits. The pelvis origin is midway between the hip (acetabulum) centres; its axes are level "
      "with the ground in the standing pose, so `pelvis_ty` is the hip height.")
    a("* **All joint coordinates are 0 in the standing pose**: the joint frames (URDF `origin rpy`) carry the "
      "standing angles. Positive: hip flexion (femoral protraction), hip adduction, hip internal rotation; knee "
      "extension; intertarsal (ankle) flexion, i.e. the tarsometatarsus swinging cranially towards the "
      "tibiotarsus; MTP extension (digits dorsiflexed). These are OpenSim's human signs on the same axes, which "
      "is why a knee extensor or an ankle flexor has a positive moment arm.")
    a("* The left side mirrors the right across the sagittal plane (z -> -z): points and COMs negate z, rpy "
      "negates roll and pitch (all are 0 here), axes are mirrored as axial vectors (hip adduction about -x and "
      "rotation about -y on the left), so the same sign means the same anatomical motion on both sides. "
      "predgait derives the mirror map from the `_l`/`_r` names and the axes (`predgait info` shows it: every "
      "limb coordinate maps to its partner with sign +1; `pelvis_tz`, `pelvis_list`, `pelvis_rotation` map to "
      "themselves with sign -1).")
    a("")
    a("## Segments")
    a("")
    rows = []
    total = pel.mass
    Ip = pel.inertia
    rows.append(("`pelvis` (head, neck, trunk, tail)", "%.1f" % (1e3 * pel.mass), "%.1f" % (100 * pel.mass / BODY_MASS),
                 "-", v3(pel.com), "%s %s %s; Ixy %s" % (f(Ip[0][0]), f(Ip[1][1]), f(Ip[2][2]), f(Ip[0][1])),
                 "mass: remainder of 545 g [SA]; COM, inertia [R]"))
    lengths = {"femur": L_FEMUR, "tibiotarsus": L_TIBIO, "tarsometatarsus": L_TMT, "digits": L_DIGITS}
    for key in ("femur", "tibiotarsus", "tarsometatarsus", "digits"):
        s = segs[key]
        total += 2 * s.mass
        I = s.inertia
        rows.append(("`%s_r` (x2)" % key, "%.2f" % (1e3 * s.mass), "%.2f" % (100 * s.mass / BODY_MASS),
                     "%.0f" % (1e3 * lengths[key]), v3(s.com), "%s %s %s" % (f(I[0][0]), f(I[1][1]), f(I[2][2])), "[R]"))
    a(md_table(("link", "mass g", "% body mass", "length mm", "COM in link frame (m)",
                "inertia about COM Ixx Iyy Izz (kg m^2)", "source"), rows))
    a("")
    a("**Sum of segment masses: %.4f kg (%.1f g) against the 545 g of [SA].** Per leg %.1f g (%.2f %% of body "
      "mass); the pelvis body %.1f g." % (total, 1e3 * total, 1e3 * sum(s.mass for s in segs.values()),
                                          100 * sum(s.mass for s in segs.values()) / BODY_MASS, 1e3 * pel.mass))
    a("")
    a("Derivations [R]:")
    a("")
    a("* Lengths (interarticular): femur %.0f mm, tibiotarsus %.0f mm, tarsometatarsus %.0f mm (leg length %.0f mm), "
      "digits %.0f mm (digit III with claw). Not published in [CB]'s text; chosen as guineafowl-like avian "
      "proportions scaled geometrically to 545 g ([SF12] finds Eudromia's intralimb proportions close to those "
      "of other small ground birds)."
      % (1e3 * L_FEMUR, 1e3 * L_TIBIO, 1e3 * L_TMT, 1e3 * (L_FEMUR + L_TIBIO + L_TMT), 1e3 * L_DIGITS))
    a("* Limb masses: thigh %.1f %%, shank %.1f %%, tarsometatarsus %.1f %%, digits %.2f %% of body mass per leg, so "
      "that each leg is %.1f %% of body mass and holds its MTU mass (%.1f g, see Muscles: 65 %% of it on the thigh, "
      "35 %% on the shank, as in [HEM]'s muscle list) plus bone, skin and feathers."
      % (100 * MASS_FRACTION["femur"], 100 * MASS_FRACTION["tibiotarsus"], 100 * MASS_FRACTION["tarsometatarsus"],
         100 * MASS_FRACTION["digits"], 100 * sum(MASS_FRACTION.values()), 1e3 * BODY_MASS * LEG_MUSCLE_FRACTION))
    a("* Limb COMs at %s of the segment length from the proximal joint (femur, tibiotarsus, tarsometatarsus; the "
      "muscle bellies sit proximally); radii of gyration about the COM %s (transverse) and %s (longitudinal) of "
      "the length (a uniform rod has 0.289 transverse). Digits: COM 0.4 L from the MTP, 2 mm plantar; radii "
      "0.29 L (transverse) and 0.10 L (along the digits)."
      % ("/".join("%.2f" % SEGMENT_SHAPE[k][0] for k in ("femur", "tibiotarsus", "tarsometatarsus")),
         "/".join("%.2f" % SEGMENT_SHAPE[k][1] for k in ("femur", "tibiotarsus", "tarsometatarsus")),
         "/".join("%.2f" % SEGMENT_SHAPE[k][2] for k in ("femur", "tibiotarsus", "tarsometatarsus"))))
    a("* Pelvis body: a solid ellipsoid trunk (semi-axes %s m) of %.1f g plus the head and neck as a %.0f g lump "
      "(a 2 cm sphere) %.0f mm cranial and %.0f mm dorsal of the trunk centre; the two are placed so that their "
      "common COM is %.1f mm cranial and %.0f mm ventral of the hip centres. The cranial offset is not chosen "
      "freely: it puts the whole-body COM straight above the contact sphere centres in the standing pose "
      "(static balance; whole-body COM x = %.1f mm = sphere centre x). Inertia about that COM by the parallel-axis "
      "theorem (hence the Ixy product)."
      % (" x ".join("%.3f" % x for x in TRUNK_SEMI_AXES), 1e3 * (pel.mass - HEAD_NECK_MASS), 1e3 * HEAD_NECK_MASS,
         1e3 * HEAD_NECK_OFFSET[0], 1e3 * HEAD_NECK_OFFSET[1], 1e3 * pel.com[0], -1e3 * pel.com[1],
         1e3 * x_contact))
    a("")
    a("## Joints and the standing pose")
    a("")
    rows = [("`ground_pelvis`", "floating", "-", "-", "tx, ty, tz (ground axes), then tilt z, list x, rotation y "
             "(biped3d's order)", "[SA] (6-DOF pelvis)")]
    for link, parent, jname, xyz, rpy, axes in joints("r"):
        rows.append(("`%s`" % jname, "floating" if len(axes) > 1 else "revolute", v3(xyz), v3(rpy),
                     ", ".join("%s %s" % (c, v3(ax)) for _, ax, c in axes),
                     "axes as [CB] (and the 18-DOF topology of [SA]); geometry [R]"))
    a(md_table(("joint (right)", "type", "origin in parent (m)", "origin rpy (rad)", "axes", "source"), rows))
    a("")
    a("The hip joint frame is pitched so that its y axis runs along the femur: hip rotation is long-axis rotation "
      "and adduction is about the axis perpendicular to the femur in the parasagittal plane. The origin pitches "
      "put the bones in the standing pose [R] (segment angles below the horizontal; [SF12]: Eudromia moves with "
      "crouched, largely parasagittal limbs):")
    a("")
    rows = [("femur (hip to knee), cranioventral", deg(STAND_FEMUR), "hip frame pitch %s" % deg(PHI_FEMUR)),
            ("tibiotarsus (knee to intertarsal joint), caudoventral", deg(STAND_TIBIO),
             "knee included angle %s" % deg(math.pi - STAND_FEMUR - STAND_TIBIO)),
            ("tarsometatarsus (intertarsal joint to MTP), cranioventral", deg(STAND_TMT),
             "intertarsal included angle %s" % deg(STAND_TIBIO + STAND_TMT)),
            ("digits", "0 (flat)", "MTP included angle %s (dorsal side)" % deg(math.pi - STAND_TMT)),
            ("synsacrum (pelvic landmarks)", "raised %s cranially" % deg(PELVIS_PITCH), "-")]
    a(md_table(("segment", "angle below horizontal (deg)", "joint"), rows))
    a("")
    poses = link_poses({"pelvis_ty": h})
    knee = to_ground(poses, "tibiotarsus_r", (0, 0, 0))
    itj = to_ground(poses, "tarsometatarsus_r", (0, 0, 0))
    mtp = to_ground(poses, "digits_r", (0, 0, 0))
    com = whole_body_com({"pelvis_ty": h})
    a("**Standing hip height %.1f mm** (`pelvis_ty` default %s m): with every coordinate at its default the two "
      "contact spheres' lowest points lie on y = 0 (checked by `tests/models/test_tinamou_model.cpp`). Joint "
      "centres in the standing pose (x, y, mm): knee %.1f, %.1f; intertarsal %.1f, %.1f; MTP %.1f, %.1f. "
      "Whole-body COM %.1f mm cranial of the hips and %.1f mm above the ground."
      % (1e3 * h, f(h), 1e3 * knee[0], 1e3 * knee[1], 1e3 * itj[0], 1e3 * itj[1], 1e3 * mtp[0], 1e3 * mtp[1],
         1e3 * com[0], 1e3 * com[1]))
    a("")
    a("Against the literature: **no measured standing hip height of *Eudromia* could be retrieved** for this "
      "reconstruction ([CB]'s Fig 2 shows the model standing; its legend gives no hip height). The value follows "
      "from the assumed segment lengths and standing angles. Its relative height h / (femur + tibiotarsus + "
      "tarsometatarsus) = %.2f is that of a crouched posture, as small ground birds stand and move ([SF12] for "
      "Eudromia). Checking h against a measured tinamou value (e.g. from the forceplate/XROMM birds of [CB]) is "
      "the first thing to do when one is available; the gait problem derives its cold-start stride from h."
      % (h / (L_FEMUR + L_TIBIO + L_TMT)))
    a("")
    a("## Coordinates, passive torques and damping")
    a("")
    s_tau, s_t = passive_scale()
    rows = []
    for c in coordinate_names():
        kind = kind_of(c)
        if c.endswith("_l"):
            continue
        lo, hi = RANGES[kind]
        d = h if c == "pelvis_ty" else 0.0
        if kind.startswith("pelvis"):
            unit = "m" if kind in ("pelvis_tx", "pelvis_ty", "pelvis_tz") else "rad"
            rows.append(("`%s`" % c, "%s .. %s %s" % (f(lo), f(hi), unit),
                         "" if unit == "m" else "%s .. %s" % (deg(lo), deg(hi)), f(d), "-", "-",
                         "[R] (the gait problem sets its own bounds on the forward translation)" if c == "pelvis_tx"
                         else "[R] (generous bounds; default: the standing hip height)" if c == "pelvis_ty"
                         else "[R] (generous bounds)"))
        else:
            lt = limit_torque(kind)
            rows.append(("`%s`" % c, "%s .. %s" % (f(lo), f(hi)), "%s .. %s" % (deg(lo), deg(hi)), "0",
                         f(joint_damping()),
                         "%s / %s, gains %s / %s N m, rates %s / %s 1/rad" % (
                             f(lt["lower_angle"]), f(lt["upper_angle"]), f(lt["lower_gain"]), f(lt["upper_gain"]),
                             f(lt["lower_rate"]), f(lt["upper_rate"])), RANGE_SOURCE[kind]))
    a(md_table(("coordinate (right; left identical)", "range", "range (deg)", "default", "damping N m s/rad",
                "limit torque: lower / upper angle, gain, rate", "range source"), rows))
    a("")
    a("Limit torques follow predgait's `tau = lower_gain exp(-lower_rate (q - lower_angle)) - upper_gain "
      "exp(upper_rate (q - upper_angle))`, PredSim's form [P] with PredSim's human parameters for the analogous "
      "joint (hip flexion, hip adduction, hip rotation, knee, ankle, MTP): rates unchanged; gains scaled by "
      "(M g h)_bird / (M g h)_human = (0.545 x %.4f) / (%.0f x %.3f) = %.4g (h the standing hip height; the human "
      "of biped3d, 70 kg, 0.876 m); and each side's angle placed 10 %% of the range inside the bound (PredSim's "
      "thresholds sit a similar distance inside the human ranges). Damping: PredSim's 0.1 N m s/rad times the "
      "dynamic-similarity factor (M g h)_b/(M g h)_h x sqrt(h_b/h_h) = %.4g x %.4g, i.e. %s N m s/rad [R]."
      % (h, HUMAN_MASS, HUMAN_HIP_HEIGHT, s_tau, s_tau, s_t, f(joint_damping())))
    a("")
    a("## Muscles")
    a("")
    a("36 MTUs per leg [SA, CB, IOB], named after the avian hindlimb muscles (abbreviations as in [H15]; FMTI "
      "femorotibialis intermedius, FPP2/FPP3 flexor perforans et perforatus digiti II/III, FP2/FP3/FP4 flexor "
      "perforatus digiti II/III/IV, i.e. [H15]'s FPPD3, FPD3, FPD4). The set is [H15]'s avian set adapted to "
      "*Eudromia*: no FHL or EHL, since *Eudromia* has no hallux [S14]; CFC present (from the tail; the ostrich "
      "lacks it); ITC split into a cranial and a caudal part (ITCa, ITCp) as in [H15]; FB added. [S14] found no "
      "IFI and no femoral head of tibialis cranialis (TCf) in their two specimens although earlier descriptions "
      "of tinamous report them; both are kept, small, as the brief's muscle list and the avian set have them.")
    a("")
    a("Parameters [Z]: PCSA = m cos(alpha) / (rho l_f) with rho = %.0f kg/m^3; F_max = %.1f MPa x PCSA; l_opt = "
      "l_f; l_ts = l_MTU(mid-range) - l_opt cos(alpha), with l_MTU(mid-range) the path length with every spanned "
      "coordinate midway between its bounds, so that the fibre is at l_opt with a slack tendon there (computed "
      "from the path, not guessed); v_max %s l_opt/s, tau_act %s s, tau_deact %s s [DG16], tendon stiffness 35 "
      "and fibre damping 0.01 (predgait's defaults, [DG16])."
      % (MUSCLE_DENSITY, SPECIFIC_TENSION / 1e6, f(V_MAX), f(TAU_ACT), f(TAU_DEACT)))
    a("")
    a("Masses [HEM, R]: one leg's MTU mass is taken as %.1f %% of body mass, %.1f g [R] (guinea fowl legs are "
      "heavier; tinamous carry large flight muscles), shared among the MTUs in proportion to [HEM]'s guinea fowl "
      "muscle masses (column 'g [HEM]'; splits and the four muscles [HEM] does not list are marked in the notes). "
      "Fascicle length l_f = ratio x l_MTU(mid-range) [R]: long parallel-fibred thigh muscles 0.5-0.75, pennate "
      "hip rotators and femorotibiales 0.3-0.8, gastrocnemii 0.13-0.15, tibialis cranialis 0.15-0.2, digital "
      "flexors and extensors 0.07-0.1 (short fibres on long tendons, the typical avian pattern). Pennation [R] "
      "likewise by architecture class, 0-25 deg."
      % (100 * LEG_MUSCLE_FRACTION, 1e3 * BODY_MASS * LEG_MUSCLE_FRACTION))
    a("")
    rows = []
    bw = BODY_MASS * G
    for m in mtus():
        rows.append(("`%s`" % m.name, ", ".join(short_coord(c) for c in m.coords), "%.2f" % m.mass_eq,
                     "%.2f" % (1e3 * m.mass), "%.2f" % m.fibre_ratio, "%.1f" % (1e3 * m.l_opt), deg(m.alpha),
                     "%.1f" % (1e6 * m.pcsa), "%.1f (%.1f)" % (m.f_max, m.f_max / bw), "%.1f" % (1e3 * m.l_mid),
                     "%.1f" % (1e3 * m.l_ts), m.note))
    a(md_table(("MTU (_r, _l)", "spans", "g [HEM]", "mass g", "l_f / l_MTU", "l_opt mm", "alpha deg", "PCSA mm^2",
                "F_max N (BW)", "l_MTU mid mm", "l_ts mm", "actions [H15] and notes"), rows))
    a("")
    tot_f = sum(m.f_max for m in mtus())
    a("Sum of F_max per leg %.0f N (%.0f body weights). In the simple MTU model of [SA] every MTU instead has "
      "F_max = 2.15 body weights (%.1f N); that override lives in the problem settings, not here." % (
          tot_f, tot_f / bw, 2.15 * bw))
    a("")
    a("### Paths")
    a("")
    a("Origin, via points and insertion, fixed in links (right side; link frames as in Conventions; pelvis points "
      "are given here in the pelvis link frame, i.e. after the %s deg synsacrum pitch). All [R], placed on the "
      "attachment regions of the avian muscles [H15, S14] and routed so that each MTU's moment arms have the "
      "signs of its actions in [H15]. Fixed via points stand in for [CB]'s wrapping surfaces:" % deg(PELVIS_PITCH))
    a("")
    a("* a **patella** point fixed in the tibiotarsus 6.5 mm proximal of the knee centre along the shaft, over "
      "which the knee extensors (IC, ILPR, ILPO, AMB, FMTL, FMTI, FMTM) run to the cnemial crest: extensor moment "
      "arm about 6 mm, positive over the whole knee range;")
    a("* the **tibial cartilage** (tibiotarsus, 7.5 mm caudal and 2 mm proximal of the intertarsal centre) and "
      "the **hypotarsus** (tarsometatarsus, 7.5 mm caudal, 3 mm distal) for the gastrocnemii, FL, FB and the "
      "digital flexors: intertarsal extensor moment arm about 5 mm, extensor over the whole range;")
    a("* the **extensor retinaculum** (cranial distal tibiotarsus) for TCf, TCt, EDL;")
    a("* a **plantar** point on the distal tarsometatarsus and a **pad** point on the digits just below the MTP, "
      "which keep the digital flexor tendons plantar of the MTP: flexor moment arm 2-6 mm over the whole MTP "
      "range;")
    a("* for the knee flexors from the distal femur (GL, GIM, the digital flexors) a femoral point 6 mm proximal "
      "and a tibial point 6 mm distal of the knee centre, 70 deg apart around it in the standing pose, stand in "
      "for the wrap around the caudal condyles: knee flexor moment arm 6 mm (flexed) to 2.5 mm (extended), "
      "flexor over the whole range.")
    a("")
    rows = []
    for m in mtus():
        rows.append(("`%s`" % m.name, "; ".join("%s (%s)" % (l[:-2] if l.endswith("_r") else l, v3(p))
                                                for l, p in muscle_points(m.entry, "r"))))
    a(md_table(("MTU", "path: link (x y z, m)"), rows))
    a("")
    a("### Geometry check")
    a("")
    a("Moment arms r = -dl/dq in mm in the standing pose (the cold start) and at mid-range; the share of random "
      "postures (uniform in the central 80 % of every spanned range) in which each expected action has its "
      "expected sign; and the normalised fibre length with a rigid tendon, sqrt((l_MTU - l_ts)^2 + (l_opt sin "
      "alpha)^2) / l_opt, over 400 uniform random postures in the full ranges and in the standing pose "
      "(1.0 at mid-range by construction).")
    a("")
    rows = []
    nflag = 0
    for m, stand, mid, share, lo, hi, ls in geometry_check():
        exp = expected_signs(m)
        ok = all(exp[c] * stand[c] > 0 for c in exp) and all(v >= 0.85 for v in share.values())
        nflag += 0 if ok else 1
        rows.append(("`%s`" % m.name, "; ".join("%s %+.1f / %+.1f" % (short_coord(c), 1e3 * stand[c], 1e3 * mid[c])
                                               for c in m.coords),
                     " ".join("%s%s %.0f%%" % (short_coord(c), "+" if exp[c] > 0 else "-", 100 * v)
                              for c, v in share.items()), "%.2f - %.2f" % (lo, hi), "%.2f" % ls))
    a(md_table(("MTU", "moment arms standing / mid-range (mm)", "expected sign held", "l_f/l_opt range",
                "l_f/l_opt standing"), rows))
    a("")
    a("%d MTU(s) hold an expected sign in less than 85 %% of the central postures (ILPR's weak abduction, which "
      "turns to adduction beyond about 20 deg of abduction). Sweeping each coordinate over its whole range with "
      "the others at 0, moment arms change sign only for AMB and IFI (adduction, in the last ~40 %% of the "
      "adduction range, where they stop adducting) and ILPR (abduction, in the last ~20 %% of the abduction "
      "range). The rigid-tendon fibre-length ranges are upper bounds over extreme combined postures; with the "
      "compliant tendon and the postures of gait they are much narrower ([CB] reports 0.5-1.21 l_opt in walking "
      "and running)." % nflag)
    a("")
    a("## Contact")
    a("")
    c = CONTACT
    a("One sphere per digits segment [SA, CB]: `contact_r` on `digits_r` at %s m (digits frame), `contact_l` "
      "mirrored; radius %s m [R] (a sphere under the middle of the digits whose bottom is 7 mm below the MTP "
      "centre, the digital pads; [CB] Fig 2H shows the sphere without the number). Stiffness %s N/m and "
      "dissipation %s s/m [SA]; static, dynamic and viscous friction %s, %s, %s s/m and transition velocity %s m/s "
      "(the OpenSim/Simbody SmoothSphereHalfSpaceForce values used by PredSim and the seed study's framework "
      "[P]); the smoothing constants take predgait's defaults (Simbody's: constant contact force 1e-5 N, Hertz "
      "smoothing 300 1/m, Hunt-Crossley smoothing 50 s/m). Ground plane y = 0, gravity %s m/s^2 down."
      % (v3(c["center"]), f(c["radius"]), f(c["stiffness"]), f(c["dissipation"]), f(c["static_friction"]),
         f(c["dynamic_friction"]), f(c["viscous_friction"]), f(c["transition_velocity"]), f(G)))
    a("")
    a("## Torque motors")
    a("")
    a("None. What was found: the project's summary of [SA] (its design notes) lists ideal torque motors "
      "only for the *Coelophysis* model (its neck, back and tail joints, and a reserve at its MTP), and [CB] and "
      "[IOB] describe the tinamou model's actuators as 36 muscle-tendon actuators per leg. Nothing retrieved "
      "mentions torque actuators on the tinamou; [SA]'s methods text itself could not be read here, so this "
      "rests on those summaries.")
    a("")
    a("## Fit quality")
    a("")
    a("`predgait fit-muscles models/tinamou/tinamou.urdf` (5000 random postures per MTU, order raised from 3 "
      "until the length and every moment-arm RMSE are within 3 mm). The default 3 mm thresholds are loose for a "
      "bird this size: several moment arms are only 4-7 mm, so a 1-3 mm RMSE is a sizeable relative error "
      "(e.g. IC's and IFI's hip moment arms). With `--tolerance 0.0005` every MTU fits within 0.5 mm too, by order "
      "6 at most (IC and ILPR 6, AMB 5, 14 MTUs 4, the rest 3; about 5 s for all 72 against 2 s at the default), "
      "so a tighter tolerance is cheap for the tinamou and worth considering for its solves.")
    a("")
    doc_tail(a, fit_section(fit_table_file), WEAKEST)
    return "\n".join(L)


def doc_tail(a, fit_table_text, weakest):
    """The end every model page shares: the fit table between its markers (replaced by --fit-table), then
    the list of where the reconstruction is weakest."""
    a(FIT_BEGIN)
    a(fit_table_text)
    a(FIT_END)
    a("")
    a("## Where the reconstruction is weakest")
    a("")
    for w in weakest:
        a("* " + w)
    a("")


RANGE_SOURCE = {
    "hip_flexion": "[R]: femur from 100 deg below to 15 deg above the horizontal",
    "hip_adduction": "[R], guided by [K14] (small ab-adduction in vivo)",
    "hip_rotation": "[K14]: femoral long-axis rotation up to 38 deg",
    "knee_angle": "[R]: included angle 40-150 deg",
    "ankle_angle": "[R]: included angle 45-175 deg",
    "mtp_angle": "[R]: included angle 60-200 deg (digits curled in swing)",
}

WEAKEST = [
    "Segment lengths, masses, COMs and inertias (all [R]): [CB]'s segment table was not available. The "
    "hip height, the limb inertia and the trunk's COM (set for static balance over the single contact sphere) "
    "follow from these choices.",
    "Muscle architecture: the masses are guinea fowl proportions [HEM] scaled to an assumed 8 % of body mass per "
    "leg; fascicle lengths are ratios of the MTU length by architecture class and pennation angles are class "
    "values, not [CB]'s dissection data. F_max therefore carries the errors of all three.",
    "Attachment points and via points: placed on the avian attachment regions and tuned for the signs of [H15]'s "
    "actions, not digitised from bones; fixed via points replace [CB]'s wrapping surfaces, so moment arms drift "
    "near the range limits (see Geometry check).",
    "Joint ranges: reasoned from avian anatomy, with [K14] for hip rotation; not [CB]'s ex-vivo ranges.",
    "Passive limit torques and damping: PredSim's human parameters scaled by dynamic similarity, not measured in "
    "birds.",
    "Contact sphere radius and position: chosen to sit under the digits; [CB] Fig 2H shows them but the numbers "
    "were not available.",
    "Activation/deactivation time constants and v_max: the human values of [DG16] (PredSim's), which the seed "
    "study's framework uses; a small bird's muscles may be faster.",
]


def generator_main(argv, urdf_text, doc_text, report, urdf_path, doc_path, then=None):
    """The command line every model generator shares: --report prints the checks; otherwise the URDF and
    its documentation page are written (the page's fit table from --fit-table FILE, if given), then
    `then()` writes whatever else the model has."""
    if "--report" in argv:
        report()
        return 0
    fit_table = None
    if "--fit-table" in argv:
        i = argv.index("--fit-table")
        if i + 1 >= len(argv):
            print("--fit-table needs a file", file=sys.stderr)
            return 2
        fit_table = argv[i + 1]
    os.makedirs(os.path.dirname(urdf_path), exist_ok=True)
    with open(urdf_path, "w") as out:
        out.write(urdf_text())
    print("wrote", os.path.relpath(urdf_path, ROOT))
    text = doc_text(fit_table)
    with open(doc_path, "w") as out:
        out.write(text)
    print("wrote", os.path.relpath(doc_path, ROOT))
    if then:
        then()
    return 0


def main(argv):
    return generator_main(argv, urdf, doc, print_report, URDF_PATH, DOC_PATH)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
