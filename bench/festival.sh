# Sourced by the benchmarks that need natural recordings (align_bench.sh, timing_bench.sh):
# Festival (kal_diphone, normal rate) as the natural talker.
#   festival_speak WORDS.txt DIR    # DIR/<word>.wav (16 kHz) for every line of WORDS.txt
festival_speak() {
  local words=$1 dir=$2
  command -v festival >/dev/null || { echo "bench: festival not installed (scripts/debian-packages.txt)" >&2; return 1; }
  mkdir -p "$dir"
  {
    echo "(voice_kal_diphone)"
    while read -r w; do
      echo "(set! utt (Utterance Text \"$w\")) (utt.synth utt) (utt.save.wave utt \"$dir/$w.wav\" 'riff)"
    done < "$words"
  } > "$dir/speak.scm"
  festival -b "$dir/speak.scm"
}
