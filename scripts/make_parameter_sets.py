#!/usr/bin/env python3
"""Writes the two bundled parameter sets, data/parameter_sets/{baseline,revised}.json.

The numbers are hand-set phonetic targets, not measurements. Where they come from:
- Ranges follow typical adult dimensions (docs/architecture.md, "Typical adult dimensions"):
  jaw opening up to ~25 deg (40-50 mm between incisors), lip protrusion 5-10 mm and mouth width
  -10..-20 mm for /uw w/, +5 mm spreading for /iy/.
- Targets encode the textbook articulations (docs/formats.md §2): bilabials close the
  lips (lower lip raised against the upper, jaw nearly closed), /f v/ tuck the lower lip under
  the upper incisors, /uw ow w/ round and protrude, /iy/ spreads, /aa/ opens the jaw (~14 deg,
  about 15 mm between the incisal edges, dominant alpha 2.5; the upper lip rises 3 mm), /th dh/ put
  the tongue tip between the teeth (jaw 6 deg, dominant alpha 4 like the tip: the incisal edges
  5.5 mm apart, the tip filling the gap under the upper edge; upper lip +2 mm, lower lip -1 mm,
  so the tip shows between the upper incisors and the lower lip), /m n ng/ lower the velum (velum_opening 1, every oral
  sound 0, rest 0.3), /l/ raises
  the tip, /k g ng/ raise the tongue body. Tongue body height follows vowel height (iy 8 > ih ey
  6 > eh 3 > ah 1 > ae -1 > aa -4 mm: /aa/ low enough that the open mouth shows the dark cavity
  above the tongue); /er/ (and /r/) bunch the tongue: tip raised and drawn
  back, body raised; /w/ is labio-velar: rounded lips and a raised tongue back (8 mm, like /uw/).
- Tongue (the B-spline tongue's control parameters, docs/formats.md "The tongue"): alveolars
  /t d n/ raise the tip 15 mm to the alveolar ridge (y 8-10 mm, z -12..-15 mm, just behind the
  upper incisors) with the tip narrowed 2 mm, the body 6 mm and forward 6 mm, and the sides
  12 mm against the upper molars' lingual gums (a full seal: the horseshoe palatogram, row 1
  closed and the outer two columns in contact back through row 6, synthetic_epg_phonetics_test),
  with a 1.5 mm groove that keeps the centre behind the closure open; /s z/ bring the tip near the ridge (12 mm)
  with a 4.5 mm central groove and the sides up 12 mm (lateral contact, the channel open in
  the front rows); /sh zh/ put the blade further back (tip drawn back, dorsum bunched 0.4)
  with a wider, deeper groove (5 mm) and the sides up only 6 mm, a wider and more posterior
  channel than /s/'s; /ch jh/ are the affricate's closure held: the blade up against the
  front of the hard palate just behind /t/'s place (tip 18 mm, advance 1.5 mm; body 8 mm up
  and 4 mm forward), no groove and the sides up 9 mm, so the palatogram closes behind its
  alveolar row (the tongue's volume within 6 % of rest: the sides at 12 mm, as /t/'s, cost
  17 %), released into /sh/ by coarticulation (the tutor shows both phases); /l/ raises the tip (16 mm) and lowers the sides 4 mm
  (lateral airflow); /k g ng/ raise the dorsum 16 mm against the velum and the back of the
  hard palate (row 8 closed all across) and draw it back; /iy/ is front and high (body 8 mm,
  sides 12 mm: lateral contact from row 2 to row 7, the centre open) with the root advanced; /aa ao/ low and back with the
  root drawn into the pharynx (-3.5, -3 mm; the open jaw itself carries the root to about
  86 mm behind the lips); /r er/ bunched (0.8, 0.9); the other vowels by height
  (tongue_body_height) and backness (tongue_body_advance, tongue_root_advance). Contact targets
  overshoot the hard palate (a vault about 15-20 mm above the upper occlusal plane, the
  junction with the soft palate 45-50 mm behind the incisors) by 1-3 mm, like the lips' press
  for /p b m/: the tongue-palate collision clamps the tongue onto the palate, so the
  coarticulated value in running speech (short of the target) still makes contact.
- What the front view shows was checked on rendered frames (render/src/render_articulation_test):
  /uw w/ close the lips round the protrusion (jaw 1.5 deg, lower lip +5 / +3.5, upper lip -1.5,
  dominant) so the incisors hide; /f v/ raise the lower lip 4 mm with a dominant jaw (alpha 8)
  so that in running speech it covers the upper incisal edge.
- Diphthongs /ay aw oy ey ow/ are moving targets: the ordinary definition is the onset and an
  "offglide" block (docs/formats.md) holds the second target, peaking late in the segment:
  /ay/ open to spread and high-front, /aw/ open and unrounded to rounded, /oy/ rounded to spread,
  /ey/ mid-front to high-front, /ow/ rounded to rounder. /aw/'s rounding is not anticipated
  early: its offglide rises fast and late (theta_anticipatory 20 /s) so the lips round only in
  the second half of the segment.
- Dominance: alpha 1, theta 12 /s, c 1 by default (Cohen & Massaro 1993 use exponential
  dominance of this order); /s t d n/ etc. are weak for lip shape (alpha 0.3) so that a strong
  rounded vowel spreads over them (seed Figure 1, "stew"); lip closure of /p b m/, the tuck of
  /f v/ and the tongue tip of /th dh/ are dominant (alpha 2-6) because they are visible goals.
Rerun: python3 scripts/make_parameter_sets.py  (deterministic; the JSON files are committed).
"""
import copy
import json
import os

PARAMETERS = [  # name, min, max, neutral, unit
    ("jaw_rotation", 0.0, 25.0, 1.0, "deg"),
    ("jaw_thrust", -3.0, 6.0, 0.0, "mm"),
    ("mouth_width", -20.0, 10.0, 0.0, "mm"),
    ("lip_protrusion", 0.0, 12.0, 0.0, "mm"),
    ("lip_rounding", 0.0, 1.0, 0.0, "fraction"),
    ("lip_retraction", 0.0, 1.0, 0.0, "fraction"),
    ("upper_lip_raise", -3.0, 6.0, 0.0, "mm"),
    ("lower_lip_raise", -4.0, 10.0, 0.0, "mm"),
    ("lower_lip_tuck", 0.0, 1.0, 0.0, "fraction"),
    ("lower_lip_roll", 0.0, 1.0, 0.0, "fraction"),
    ("cheek_hollow", 0.0, 1.0, 0.0, "fraction"),
    ("philtrum_indent", 0.0, 1.0, 0.0, "fraction"),
    ("tongue_tip_height", -4.0, 18.0, 0.0, "mm"),
    ("tongue_tip_advance", -6.0, 14.0, 0.0, "mm"),
    ("tongue_body_height", -4.0, 16.0, 0.0, "mm"),
    ("tongue_body_advance", -8.0, 8.0, 0.0, "mm"),
    ("tongue_tip_width", -8.0, 4.0, 0.0, "mm"),
    ("tongue_groove", 0.0, 6.0, 0.0, "mm"),
    ("tongue_sides_height", -6.0, 14.0, 0.0, "mm"),
    ("tongue_root_advance", -8.0, 6.0, 0.0, "mm"),
    ("tongue_dorsum_bunch", 0.0, 1.0, 0.0, "fraction"),
    # Neutral 0.3: at rest the speaker breathes through the nose, the velum partly lowered
    # (docs/architecture.md, "Hard palate and velum"); "sil" keeps it. Every speech sound sets
    # its own target (VELUM below), so the rest value shows only in pauses.
    ("velum_opening", 0.0, 1.0, 0.3, "fraction"),
]

# /p b m/ take 2 deg (teeth just apart): their lower_lip_raise of 4 mm overshoots the 3 mm at
# which the lips just meet, into a press (the head's lip contact constraint keeps the lips from
# passing through each other), so that the coarticulated value in running speech (about 90 %
# of the target at the /b/ of "bin") still closes the mouth (synthesis/head head_lips tests).
JAW = {  # degrees of jaw rotation per phoneme
    "sil": 1.0, "p": 2.0, "b": 2.0, "m": 2.0, "f": 2.0, "v": 2.0, "th": 6.0, "dh": 6.0,
    "s": 1.5, "z": 1.5, "sh": 2.5, "zh": 2.5, "ch": 2.5, "jh": 2.5, "t": 3.0, "d": 3.0,
    "n": 3.0, "l": 4.0, "r": 3.5, "k": 4.0, "g": 4.0, "ng": 4.0, "hh": 6.0, "w": 2.5, "y": 2.5,
    "aa": 14.0, "ae": 12.0, "ah": 9.0, "ao": 11.5, "aw": 12.0, "ay": 12.0, "eh": 8.0,
    "er": 5.0, "ey": 7.0, "ih": 4.5, "iy": 3.0, "ow": 7.5, "oy": 9.0, "uh": 5.0, "uw": 1.5,
}

# (parameter, {phoneme: target}) rows; a phoneme absent from a row keeps the neutral value.
TARGETS = {
    "jaw_thrust": {"s": 1.0, "z": 1.0, "sh": 1.0, "zh": 1.0, "ch": 1.0, "jh": 1.0, "th": 1.5,
                   "dh": 1.5, "iy": 0.5, "f": -1.0, "v": -1.0},
    "mouth_width": {"uw": -15.0, "w": -16.0, "ow": -10.0, "oy": -8.0, "uh": -6.0, "ao": -5.0,
                    "aw": 1.0, "ay": -1.0, "aa": -5.0, "r": -6.0, "er": -4.0, "sh": -6.0, "zh": -6.0, "ch": -6.0,
                    "jh": -6.0, "iy": 5.0, "ih": 3.0, "ey": 3.0, "eh": 2.0, "ae": 3.0,
                    "s": 2.0, "z": 2.0, "y": 4.0},
    "lip_protrusion": {"uw": 8.0, "w": 7.0, "ow": 6.0, "oy": 5.0, "uh": 4.0, "ao": 3.0,
                       "sh": 5.0, "zh": 5.0, "ch": 5.0, "jh": 5.0, "r": 3.0, "er": 2.0},
    "lip_rounding": {"uw": 0.9, "w": 0.9, "ow": 0.7, "oy": 0.6, "uh": 0.5, "ao": 0.4,
                     "r": 0.4, "er": 0.3, "sh": 0.5, "zh": 0.5, "ch": 0.5, "jh": 0.5},
    "lip_retraction": {"iy": 0.7, "ih": 0.4, "ey": 0.5, "eh": 0.3, "ae": 0.3, "s": 0.4,
                       "z": 0.4, "y": 0.6},
    "upper_lip_raise": {"uw": -1.5, "w": -1.5, "f": 4.0, "v": 4.0, "aa": 3.0, "ae": 2.0, "ao": 1.5, "sh": 2.0, "zh": 2.0, "ch": 2.0, "jh": 2.0,
                        "r": 1.0, "p": -0.5, "b": -0.5, "m": -0.5, "th": 2.0, "dh": 2.0},
    "lower_lip_raise": {"uw": 5.0, "w": 3.5, "p": 4.0, "b": 4.0, "m": 4.0, "f": 4.0, "v": 4.0, "aa": 1.5, "ae": 1.5,
                        "ao": 1.5, "th": -1.0, "dh": -1.0},
    "lower_lip_tuck": {"f": 0.9, "v": 0.9},
    "lower_lip_roll": {"f": 0.5, "v": 0.5, "p": 0.2, "b": 0.2, "m": 0.2},
    "cheek_hollow": {"uw": 0.4, "w": 0.4, "ow": 0.3, "oy": 0.2},
    "philtrum_indent": {"p": 0.3, "b": 0.3, "m": 0.3, "uw": 0.3, "w": 0.3},
    "tongue_tip_height": {"t": 15.0, "d": 15.0, "n": 15.0, "l": 18.0, "s": 12.0, "z": 12.0,
                          "sh": 12.0, "zh": 12.0, "ch": 18.0, "jh": 18.0, "th": 7.0, "dh": 7.0,
                          "r": 6.0, "er": 6.0, "iy": 3.0, "ih": 2.0, "ey": 2.0, "y": 3.0},
    "tongue_tip_advance": {"th": 12.0, "dh": 12.0, "t": 2.5, "d": 2.5, "n": 2.5, "l": 3.0, "ch": 1.5, "jh": 1.5,
                           "s": 3.5, "z": 3.5, "iy": 2.0, "aa": -1.0, "ao": -2.0, "k": -3.0,
                           "g": -3.0, "ng": -3.0, "uw": -2.0, "r": -2.0, "er": -3.0},
    "tongue_body_height": {"k": 16.0, "g": 16.0, "ng": 16.0, "iy": 8.0, "ih": 6.0, "ey": 4.0,
                           "eh": 3.0, "ah": 1.0, "ae": -1.0, "y": 9.0, "uw": 7.0, "uh": 5.0,
                           "ow": 3.0, "oy": 1.0, "ay": -1.5, "aw": -1.5, "er": 5.0, "r": 3.0,
                           "w": 8.0, "sh": 8.0, "zh": 8.0, "ch": 8.0, "jh": 8.0, "aa": -4.0,
                           "ao": -1.0, "t": 6.0, "d": 6.0, "n": 6.0},
    # (/aa ao/ less than their backness suggests: the open jaw draws the whole tongue back, and
    # more put the root's sides into the pharynx's lateral walls.)
    "tongue_body_advance": {"iy": 5.0, "ih": 4.0, "ey": 3.0, "y": 5.0, "eh": 3.0, "ae": 2.0,
                            "k": -3.0, "g": -3.0, "ng": -3.0, "uw": -4.0, "ow": -4.0,
                            "aa": -2.0, "ao": -2.5, "uh": -3.0, "w": -4.0, "r": -2.0,
                            "er": -2.0, "ay": -3.0, "aw": -2.0, "oy": -4.0, "t": 6.0, "d": 6.0, "n": 6.0,
                            "ch": 4.0, "jh": 4.0},
    # Tip narrowed for the apical and grooved consonants, spread between the teeth for /th dh/.
    "tongue_tip_width": {"t": -2.0, "d": -2.0, "n": -2.0, "s": -3.0, "z": -3.0, "l": -3.0,
                         "sh": -2.0, "zh": -2.0, "ch": -2.0, "jh": -2.0, "r": -2.0, "er": -2.0,
                         "th": 2.0, "dh": 2.0},
    # Central groove: /s z/ narrow and deep, /sh zh ch jh/ wider and deeper (Stone et al. 1992).
    "tongue_groove": {"s": 4.5, "z": 4.5, "sh": 5.0, "zh": 5.0, "ch": 0.0, "jh": 0.0, "r": 1.5,
                      "er": 1.5, "th": 0.5, "dh": 0.5, "iy": 1.0, "ey": 0.5, "y": 1.0, "t": 1.5, "d": 1.5, "n": 1.5},
    # Lateral margins up to the upper molars (the seal of /t d n s z sh/, the sides of /iy/),
    # down for the lateral /l/.
    "tongue_sides_height": {"t": 12.0, "d": 12.0, "n": 12.0, "s": 12.0, "z": 12.0, "sh": 6.0,
                            "zh": 6.0, "ch": 9.0, "jh": 9.0, "iy": 12.0, "ih": 3.5, "ey": 4.0,
                            "eh": 2.0, "ae": 1.0, "y": 5.0, "k": 6.0, "g": 6.0, "ng": 6.0,
                            "r": 3.0, "er": 3.0, "th": 2.0, "dh": 2.0, "l": -4.0, "aa": -1.0,
                            "ao": -1.0},
    # Tongue root: advanced for the front vowels, drawn back into the pharynx for the low back ones.
    "tongue_root_advance": {"iy": 4.0, "ih": 2.0, "ey": 2.0, "y": 4.0, "eh": 1.0, "uw": 1.0,
                            "aa": -2.1, "ao": -2.0, "ah": -1.5, "ae": -1.5, "oy": -2.0,
                            "aw": -2.5, "ay": -2.5, "ow": -2.0, "uh": -1.0, "er": -2.0,
                            "r": -3.0, "k": -1.0, "g": -1.0, "ng": -1.0},
    # Bunching of the dorsum: the bunched /r er/, the raised blade of the post-alveolars.
    "tongue_dorsum_bunch": {"r": 0.8, "er": 0.9, "sh": 0.4, "zh": 0.4, "ch": 0.35, "jh": 0.35,
                            "k": 0.2, "g": 0.2, "ng": 0.2, "uw": 0.2},
}
TARGETS["jaw_rotation"] = JAW
# The velum is lowered (port open) for the nasals and raised (closed) for every oral sound.
TARGETS["velum_opening"] = {ph: (1.0 if ph in ("m", "n", "ng") else 0.0) for ph in [
    "aa", "ae", "ah", "ao", "aw", "ay", "b", "ch", "d", "dh", "eh", "er", "ey", "f", "g", "hh", "ih",
    "iy", "jh", "k", "l", "m", "n", "ng", "ow", "oy", "p", "r", "s", "sh", "t", "th", "uh", "uw", "v",
    "w", "y", "z", "zh"]}

# Diphthong offglides: the second target of the moving vowel, per parameter (the onset is the
# phoneme's ordinary row above). Every diphthong's onset peaks at 30 % of the segment and its
# offglide at 80 %; an offglide definition takes the onset's dominance unless OFFGLIDE_DOMINANCE
# says otherwise.
OFFGLIDE_TIMING = {"onset_peak_fraction": 0.3, "peak_fraction": 0.8}
OFFGLIDES = {
    "ay": {"jaw_rotation": 4.5, "mouth_width": 4.0, "lip_retraction": 0.5, "tongue_body_height": 6.0,
           "tongue_body_advance": 4.0, "tongue_tip_height": 2.0, "tongue_sides_height": 4.0,
           "tongue_root_advance": 3.0},
    "aw": {"jaw_rotation": 5.0, "mouth_width": -11.0, "lip_protrusion": 5.5, "lip_rounding": 0.7,
           "cheek_hollow": 0.2, "tongue_body_height": 5.0, "tongue_body_advance": -4.0,
           "tongue_root_advance": 0.5, "tongue_dorsum_bunch": 0.2},
    "oy": {"jaw_rotation": 4.5, "mouth_width": 3.0, "lip_protrusion": 1.0, "lip_rounding": 0.1,
           "lip_retraction": 0.4, "cheek_hollow": 0.0, "tongue_body_height": 6.0,
           "tongue_body_advance": 4.0, "tongue_tip_height": 2.0, "tongue_sides_height": 4.0,
           "tongue_root_advance": 3.0},
    "ey": {"jaw_rotation": 3.5, "mouth_width": 4.5, "lip_retraction": 0.6, "tongue_body_height": 7.5,
           "tongue_body_advance": 5.0, "tongue_tip_height": 3.0, "tongue_sides_height": 5.0,
           "tongue_root_advance": 3.5},
    "ow": {"jaw_rotation": 4.5, "mouth_width": -13.0, "lip_protrusion": 7.0, "lip_rounding": 0.85,
           "cheek_hollow": 0.4, "tongue_body_height": 5.0, "tongue_body_advance": -4.0,
           "tongue_root_advance": 1.0, "tongue_dorsum_bunch": 0.2},
}
# (phonemes, parameters, alpha) for offglide definitions, over the inherited onset dominance:
# the spread or rounded end of a diphthong is a visible goal like that of /iy/ or /uw/.
OFFGLIDE_DOMINANCE = [
    (["ay", "oy", "ey"], ["lip_retraction", "mouth_width"], 2.0),
    (["aw", "ow"], ["lip_protrusion", "lip_rounding", "mouth_width", "cheek_hollow"], 2.0),
]
# (phonemes, parameters, theta_anticipatory) for offglide definitions: /aw/ opens unrounded and
# rounds only in its second half, so its rounding offglide rises fast and late (20 /s, against
# the ordinary 12 /s) instead of being anticipated like the rounding of /uw w ow oy/.
OFFGLIDE_ANTICIPATORY = [(["aw"], ["lip_protrusion", "lip_rounding", "mouth_width", "cheek_hollow"], 20.0)]

LIP_SHAPE = ["lip_protrusion", "lip_rounding", "mouth_width", "lip_retraction", "cheek_hollow"]
WEAK_FOR_LIPS = ["s", "z", "t", "d", "n", "l", "k", "g", "ng", "hh", "th", "dh", "y"]
# (phonemes, parameters, alpha): dominant or weak definitions, applied in order.
DOMINANCE = [
    (WEAK_FOR_LIPS, LIP_SHAPE, 0.3),
    (["uw", "w", "ow", "oy"], ["lip_protrusion", "lip_rounding", "mouth_width", "cheek_hollow"], 2.0),
    # The small opening of /uw w/: the lips close in round the protrusion (no incisors in view).
    (["uw", "w"], ["lower_lip_raise", "upper_lip_raise"], 2.0),
    (["iy", "ih", "ey"], ["lip_retraction", "mouth_width"], 2.0),
    (["p", "b", "m"], ["lower_lip_raise", "upper_lip_raise", "lower_lip_roll", "jaw_rotation"], 6.0),
    (["f", "v"], ["lower_lip_tuck", "lower_lip_raise", "lower_lip_roll", "upper_lip_raise"], 5.0),
    # The jaw holds the lower lip up against the upper incisors (an open vowel next must not pull it away).
    (["f", "v"], ["jaw_rotation"], 8.0),
    # An open jaw is the visible goal of the open vowels (a lipreader sees it first).
    (["aa", "ae", "ao", "aw", "ay"], ["jaw_rotation"], 2.5),
    (["th", "dh"], ["tongue_tip_advance", "tongue_tip_height"], 4.0),
    # The tip can only pass between the incisors when the jaw holds them apart: as dominant as the tip.
    (["th", "dh"], ["jaw_rotation"], 4.0),
    (["t", "d", "n", "l", "s", "z"], ["tongue_tip_height"], 3.0),
    (["k", "g", "ng"], ["tongue_body_height"], 3.0),
    # Velum: obstruents need a sealed port to build up oral pressure (strongly oral); vowels,
    # glides, liquids and /hh/ are only weakly specified, so a following nasal's lowering is
    # anticipated through them (anticipatory nasalisation of English vowels before nasals).
    (["p", "b", "t", "d", "k", "g", "f", "v", "th", "dh", "s", "z", "sh", "zh", "ch", "jh"], ["velum_opening"], 2.0),
    (["aa", "ae", "ah", "ao", "aw", "ay", "eh", "er", "ey", "ih", "iy", "ow", "oy", "uh", "uw", "w",
      "y", "l", "r", "hh"], ["velum_opening"], 0.5),
]
# Rounded vowels anticipate over weak consonants (seed Figure 1): a slower anticipatory rate.
ANTICIPATORY = [(["uw", "w", "ow", "oy"], ["lip_protrusion", "lip_rounding", "mouth_width"], 10.0)]
# ... but not the offglides: /aw/ must not round early (only their onsets take ANTICIPATORY).

PHONEMES = ["aa", "ae", "ah", "ao", "aw", "ay", "b", "ch", "d", "dh", "eh", "er", "ey", "f", "g",
            "hh", "ih", "iy", "jh", "k", "l", "m", "n", "ng", "ow", "oy", "p", "r", "s", "sh", "t",
            "th", "uh", "uw", "v", "w", "y", "z", "zh", "sil"]

DEFAULTS = {"alpha": 1.0, "theta_anticipatory": 12.0, "theta_carryover": 12.0, "c": 1.0,
            "peak_offset_s": 0.0}


def definition(target, alpha, theta_anticipatory):
    return {"target": target, "alpha": alpha, "theta_anticipatory": theta_anticipatory,
            "theta_carryover": DEFAULTS["theta_carryover"], "c": DEFAULTS["c"],
            "peak_offset_s": DEFAULTS["peak_offset_s"]}


def matching(rules, ph, pname, value):
    """The value of the last (phonemes, parameters, value) rule naming ph and pname."""
    for phs, params, v in rules:
        if ph in phs and pname in params:
            value = v
    return value


def build(name, description, targets, dominance, anticipatory, offglides):
    segments = {}
    ranges = {p[0]: (p[1], p[2]) for p in PARAMETERS}
    for ph in PHONEMES:
        entry = {}
        for pname, lo, hi, neutral, _ in PARAMETERS:
            target = targets.get(pname, {}).get(ph, neutral)
            assert lo <= target <= hi, (name, ph, pname)
            entry[pname] = definition(target, matching(dominance, ph, pname, DEFAULTS["alpha"]),
                                      matching(anticipatory, ph, pname, DEFAULTS["theta_anticipatory"]))
        if ph in offglides:
            defs = {}
            for pname, _, _, _, _ in PARAMETERS:  # set order, as the loader writes it back
                if pname not in offglides[ph]:
                    continue
                target = offglides[ph][pname]
                assert ranges[pname][0] <= target <= ranges[pname][1], (name, ph, "offglide", pname)
                defs[pname] = definition(target, matching(OFFGLIDE_DOMINANCE, ph, pname, entry[pname]["alpha"]),
                                         matching(OFFGLIDE_ANTICIPATORY, ph, pname, DEFAULTS["theta_anticipatory"]))
            entry["offglide"] = dict(OFFGLIDE_TIMING, definitions=defs)
        segments[ph] = entry
    return {
        "format": "visemelab.parameter-set.v1",
        "name": name,
        "description": description,
        "parameters": {p[0]: {"min": p[1], "max": p[2], "neutral": p[3], "unit": p[4]} for p in PARAMETERS},
        "defaults": DEFAULTS,
        "segments": segments,
    }


def revised_tables():
    """The second set: what a lab would change after a first experiment showed lip shapes and
    the /th/ tongue too weak. Documented in data/parameter_sets/README.md."""
    t = copy.deepcopy(TARGETS)
    g = copy.deepcopy(OFFGLIDES)
    for ph in ["uw", "w", "ow"]:
        t["lip_protrusion"][ph] = min(12.0, t["lip_protrusion"][ph] * 1.25)
        t["mouth_width"][ph] = max(-20.0, t["mouth_width"][ph] * 1.2)
    for ph in ["ow", "aw"]:  # the rounded ends of diphthongs, likewise
        g[ph]["lip_protrusion"] = min(12.0, g[ph]["lip_protrusion"] * 1.25)
        g[ph]["mouth_width"] = max(-20.0, g[ph]["mouth_width"] * 1.2)
    t["tongue_tip_advance"]["th"] = t["tongue_tip_advance"]["dh"] = 14.0
    t["lower_lip_tuck"]["f"] = t["lower_lip_tuck"]["v"] = 1.0
    # The fuller tuck carries the lip higher; raised the full 4 mm as well it would press the
    # upper incisal edges into the lip (synthesis/head teeth test), so it keeps 1.5 mm.
    t["lower_lip_raise"]["f"] = t["lower_lip_raise"]["v"] = 1.5
    t["jaw_rotation"]["aa"] = 16.0
    t["jaw_rotation"]["ae"] = 13.5
    dom = list(DOMINANCE) + [(["p", "b", "m"], ["lower_lip_raise", "upper_lip_raise"], 8.0)]
    ant = [(["uw", "w", "ow", "oy"], ["lip_protrusion", "lip_rounding", "mouth_width"], 8.0)]
    return t, dom, ant, g


def main():
    root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data", "parameter_sets")
    os.makedirs(root, exist_ok=True)
    sets = {
        "baseline": build("baseline", "Hand-set phonetic targets (scripts/make_parameter_sets.py); "
                          "see data/parameter_sets/README.md.", TARGETS, DOMINANCE, ANTICIPATORY, OFFGLIDES),
        "revised": build("revised", "baseline with stronger /uw w ow/ protrusion and narrowing (x1.25, x1.2), "
                         "and of the /ow aw/ offglides, earlier rounding anticipation (theta 8), /th dh/ tip fully between the teeth, "
                         "full /f v/ tuck (lower-lip raise kept at 1.5 mm), wider /aa ae/ jaw, more dominant /p b m/ closure (alpha 8).",
                         *revised_tables()),
    }
    for name, doc in sets.items():
        with open(os.path.join(root, name + ".json"), "w") as f:
            f.write(json.dumps(doc, indent=2) + "\n")


if __name__ == "__main__":
    main()
