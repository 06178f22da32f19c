#!/usr/bin/env python3
"""Writes data/parameter_sets/asymmetric-example.json from baseline.json: a talker whose mouth
opens more on the right (seed section 5, Figure 13). The lip raises and the mouth width are
given per side (<name>_left / <name>_right, docs/formats.md "Sides"); on the head's right the
upper lip rises 2 mm more and the lower lip drops 2 mm more than on its left wherever the
baseline moves them, within the ranges, and the right side's lip definitions are twice as
dominant (alpha x 2), so it also gets there earlier. Run from the repository root."""
import json
from collections import OrderedDict

SIDED = ["upper_lip_raise", "lower_lip_raise", "mouth_width"]
SHIFT_MM = {"upper_lip_raise": 2.0, "lower_lip_raise": -2.0, "mouth_width": 0.0}

with open("data/parameter_sets/baseline.json") as f:
    base = json.load(f, object_pairs_hook=OrderedDict)
ranges = base["parameters"]


def split(obj, right_of):
    out = OrderedDict()
    for key, value in obj.items():
        if key == "offglide":  # a diphthong's second target: its definitions are keyed by parameter too
            value = OrderedDict(value)
            value["definitions"] = split(value["definitions"], right_of)
            out[key] = value
        elif key in SIDED:
            out[key + "_left"] = value
            out[key + "_right"] = right_of(key, value)
        else:
            out[key] = value
    return out


def right_definition(name, d):
    d = OrderedDict(d)
    r = ranges[name]
    if d["target"] != r["neutral"]:
        d["target"] = min(r["max"], max(r["min"], d["target"] + SHIFT_MM[name]))
    d["alpha"] = 2.0 * d["alpha"]
    return d


out = OrderedDict()
for key, value in base.items():
    if key == "name":
        out[key] = "asymmetric-example"
    elif key == "description":
        out[key] = ("The baseline set with the lip raises and the mouth width given per side: the head's right side "
                    "opens 2 mm more at each lip and is twice as dominant (scripts/make_asymmetric_example.py).")
    elif key == "parameters":
        out[key] = split(value, lambda k, v: v)
    elif key == "segments":
        out[key] = OrderedDict((ph, split(defs, right_definition) if isinstance(defs, dict) else defs) for ph, defs in value.items())
    else:
        out[key] = value
with open("data/parameter_sets/asymmetric-example.json", "w") as f:
    json.dump(out, f, indent=2)
    f.write("\n")
