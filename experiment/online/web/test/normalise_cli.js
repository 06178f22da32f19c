// Reads a JSON array of strings from the file named first, writes their normalised forms (the
// browser's normalise.js) as a JSON array to the file named second. Used by online_test.
"use strict";
const fs = require("fs");
const normalise = require("../normalise.js");
const inputs = JSON.parse(fs.readFileSync(process.argv[2], "utf8"));
fs.writeFileSync(process.argv[3], JSON.stringify(inputs.map(normalise)));
