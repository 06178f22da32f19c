// The one normalisation of typed words, exactly as vl::Lexicon::normalise does it in C++
// (wordlists/include/visemelab/wordlists/lexicon.hpp): surrounding space, tab, CR and LF trimmed
// (nothing else: a no-break space stays and the entry is refused), ASCII A-Z lower-cased (no
// other letter changes case), the curly apostrophes U+2018 and U+2019 made straight.
// A test (online_test, NormaliseAgreesWithCpp) runs this file under node against the C++ on
// a list of tricky inputs.
(function (root) {
  "use strict";
  function isTrimmed(c) {
    return c === " " || c === "\t" || c === "\r" || c === "\n";
  }
  function normalise(entry) {
    let begin = 0;
    let end = entry.length;
    while (begin < end && isTrimmed(entry[begin])) ++begin;
    while (end > begin && isTrimmed(entry[end - 1])) --end;
    let out = "";
    for (let i = begin; i < end; ++i) {
      const code = entry.charCodeAt(i);
      if (code >= 65 && code <= 90) out += String.fromCharCode(code + 32);
      else if (code === 0x2018 || code === 0x2019) out += "'";
      else out += entry[i];
    }
    return out;
  }
  root.visemelabNormalise = normalise;
  if (typeof module !== "undefined") module.exports = normalise;
})(typeof window !== "undefined" ? window : globalThis);
