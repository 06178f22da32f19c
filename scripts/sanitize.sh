#!/usr/bin/env bash
# The test suite built with sanitizers, each in its own build folder (README, "Sanitizers and
# fuzzing"). Any finding fails the test that hit it: UBSan does not recover, ASan/TSan abort,
# LeakSanitizer fails the process at exit.
#   bash scripts/sanitize.sh asan    # every test, AddressSanitizer + UBSan (build-asan/)
#   bash scripts/sanitize.sh tsan    # the tests that run threads, ThreadSanitizer (build-tsan/)
# VISEMELAB_JOBS=N limits build parallelism (default: all cores). Run scripts/setup.sh first
# (packages). .ci/run runs both phases after the normal suite (README, "Testing").
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
kind="${1:?usage: sanitize.sh asan|tsan}"
source "$here/scripts/preset_build.sh"
# The suppression files are read by every sanitized process, including the installed copy that
# install_test runs with the source tree hidden: give them a path outside the tree.
supp="$(mktemp -d)"
trap 'rm -rf "$supp"' EXIT
cp "$here"/tools/sanitizers/*.supp "$supp"/

# Warnings are checked by the normal build (-Werror in CI); GCC at -O1 with instrumentation
# issues false -Wmaybe-uninitialized / -Wstringop-* warnings, so they do not stop these builds.
configure() {
  configure_preset "$1" -DVISEMELAB_WERROR=OFF
}

# Tests not run under a sanitizer, as ctest -E regexes, each with its reason. They still run in
# the normal build (scripts/test.sh).
asan_excluded=(
  # four station windows whose first frames must agree within 20 ms: a real-time measurement,
  # which the sanitizer's slowdown on two shared cores would turn into a test of the machine.
  # The stations' protocol, clock sync, coordinator and store run under ASan in stations_test.
  'stations_window_test\.'
  # renders three stimulus sets (about 2 CPU minutes normally) before it measures anything: under
  # ASan it would approach its 600 s timeout. The code it drives runs under ASan in features_test
  # (the features folder, the DTW model) and features_extract_test (DCT, mouth region, geometry).
  'observe_cli_test\.'
  # the tutor's window playing a word at 1 and 1/4 speed, timed to within a frame, silent and
  # with its (time-stretched) speech through a JACK dummy: both cases start AQuarterSpeed (see below)
  'tutor_window_test\.TutorWindow\.AQuarterSpeed'
  # The large numerical cases below measure how well a solver recovers what it should; memory
  # errors and undefined behaviour in the same code are found by smaller cases that run here.
  # Together they took 810 of the suite's 2040 CPU seconds under ASan (CI ran over its hour).
  # - the EPG fit of three perturbed phonemes (380 s) and `fit-tongue --epg` of a word (230 s):
  #   the fit's whole path runs in TongueEpgFit.OneLoweredTongueTipRisesTowardsItsPattern and the
  #   command's in TongueFitCli's contour and surface cases
  'training_test\.TongueEpgFit\.PerturbedTKSAreFittedBackToTheirPatterns'
  'tongue_fit_cli_test\.TongueFitCli\.EpgOfAWordFittedFromAPerturbedSet'
  # - espeak-ng over the whole lexicon (85 s): the same synthesis and mapping run over varied
  #   words and the test word list in the other SpeechSynthesis cases
  'speech_test\.SpeechSynthesis\.WholeLexiconMapsAndAligns'
  # - the trainer's recovery at noise level (62 s) and the marker fit on every vertex (56 s): the
  #   trainer runs in five other cases (diphthongs, context pairs, held-out data, robust loss, stop
  #   flag), the marker fit in four
  'training_test\.TrainingTrainer\.RecoversTargetsAndReachesNoiseLevelOnHeldOutData'
  'training_test\.TrainingMarkerFit\.MarkerVerticesOnlyGiveTheWholeMeshTracks'
)
# Tests run under ASan + UBSan with LeakSanitizer off, each with its reason (memory errors and
# undefined behaviour are still fatal there):
asan_without_leak_check=(
  # `visemelab run` in a GLFW window under Xvfb: at exit LeakSanitizer reports 240 bytes in
  # three allocations (realloc 128, calloc 56 x 2) made by a shared object that was unloaded
  # before the report ("<unknown module>"), so it can be neither named nor suppressed. It
  # appears only on this GLX path: the runner's own tests (audio, clips, store, options) and
  # every EGL rendering test are leak-checked and clean.
  'runner_window_test\.'
  # the same GLX path: the view comparison runs `visemelab run` in a window, and the tutor's
  # window is a GLFW window too (its pictures, lessons and playback clock are leak-checked in
  # tutor_scene_test, tutor_lesson_test and tutor_playback_test). The tutor's timing case
  # measures real time, which the sanitizer's slowdown would make a test of the machine: it runs
  # in the normal build only.
  'view_comparison_test\.'
  'tutor_window_test\.TutorWindow\.(Top|Transparent|SideCut)'
  # the workbench's window, a GLFW window on the same path (its editing, saving and fits are
  # leak-checked in workbench_test, and its refusals of bad input in WorkbenchCli)
  'workbench_window_test\.WorkbenchWindow\.'
)
tsan_tests=(
  # training: the trainer's worker threads (vl::parallel_for over parameters). Only the trainer's
  # cases: the marker fit, corpus and file tests run on one thread, and the marker fit's
  # whole-mesh reference case alone ran over 8 minutes under TSan.
  'training_test\.TrainingTrainer\.'
  # the stimulus generator's render workers (synthetic sets)
  'stimuli_generator_test\.'
  # the clip pipeline: deform, draw, read back and encode overlapped across threads
  'render_clip_test\.'
  # espeak-ng from several threads at once (speech_test's concurrency case)
  'speech_test\.'
  # the aligner's batch workers (MFCCs through one FFTW plan, DTWs)
  'alignment_test\.Aligner\.'
  # the runner: PortAudio's callback thread, and the event log's background writer against the
  # main thread (its unit case: the window tests need the whole command line built, and this
  # phase took 771 s with it, 462 s without, on a fresh clone of two cores)
  'runner_media_test\.'
  'runner_unit_test\.RunnerEventLog\.'
  # the stations: each StationLink's network thread against the session thread, a coordinator
  # and fake stations on threads of one process (ZeroMQ's own I/O threads are not instrumented)
  'stations_test\.'
)
# Of those, the ones that measure real time (JACK's dummy driver delivering every sample on
# schedule): under TSan's 5-15x slowdown they keep their timings only with a core to themselves,
# so they run after the others, one at a time. Sharing the two cores with another TSan test, a
# 365 ms scheduling gap once broke the first of eight playback runs.
tsan_serial=(
  'runner_media_test\.RunnerAudioOutput\.'
)
tsan_targets=(training_test stimuli_generator_test render_clip_test speech_test alignment_test runner_media_test
              runner_unit_test stations_test)

join() { local IFS='|'; echo "$*"; }

case "$kind" in
  asan)
    configure asan
    cmake --build "$here/build-asan" -j"$jobs"
    export ASAN_OPTIONS="detect_leaks=1:check_initialization_order=1:strict_init_order=1:detect_stack_use_after_return=1"
    export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
    export LSAN_OPTIONS="suppressions=$supp/lsan.supp:print_suppressions=0"
    ctest --test-dir "$here/build-asan" --output-on-failure -j2 --timeout 1200 \
      -E "$(join "${asan_excluded[@]}" "${asan_without_leak_check[@]}")"
    ASAN_OPTIONS="$ASAN_OPTIONS:detect_leaks=0" \
      ctest --test-dir "$here/build-asan" --output-on-failure -j2 --timeout 1200 -R "$(join "${asan_without_leak_check[@]}")"
    ;;
  tsan)
    configure tsan
    cmake --build "$here/build-tsan" -j"$jobs" --target "${tsan_targets[@]}"
    export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$supp/tsan.supp"
    # Mesa's llvmpipe rasterises on worker threads of its own ("llvmpipe-N") that synchronise
    # with the GL thread through Mesa's primitives inside the uninstrumented swrast_dri.so:
    # ThreadSanitizer reported a race on a fence mutex with nothing but swrast_dri.so frames on
    # the racing side (render_clip_test, three reports, all at swrast_dri.so+0x6d0cac).
    # LP_NUM_THREADS=0 makes llvmpipe rasterise on the calling thread: no suppression is
    # needed, and the clip pipeline's own threads (draw, encode, PNG stages) are still checked.
    export LP_NUM_THREADS=0
    # Ceres's sparse Cholesky (SuiteSparse CHOLMOD) runs OpenMP regions inside libgomp, which
    # is not instrumented: TSan cannot see its barriers and reported races between a trainer
    # thread and libgomp's own workers in cholmod_clear_flag (training_test, two reports).
    # One OpenMP thread per solve keeps libgomp from starting workers; the trainer's pool of
    # solves (vl::parallel_for) is still checked.
    export OMP_NUM_THREADS=1
    ctest --test-dir "$here/build-tsan" --output-on-failure -j2 --timeout 1200 -R "$(join "${tsan_tests[@]}")" \
      -E "$(join "${tsan_serial[@]}")"
    ctest --test-dir "$here/build-tsan" --output-on-failure -j1 --timeout 1200 -R "$(join "${tsan_serial[@]}")"
    ;;
  *)
    echo "usage: sanitize.sh asan|tsan" >&2
    exit 2
    ;;
esac
