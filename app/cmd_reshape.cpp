// visemelab-requires: vl_reshape vl_head vl_synthesis
// `visemelab reshape`: the canonical head reshaped to a target head whose landmarks an operator
// marked (seed section 6, Figure 14) -> a talker file that render, stimuli and every head can
// use (docs/formats.md "Landmarks files", "Talker files"). Glue over vl_reshape.
#include <iostream>
#include <memory>

#include "command_registry.hpp"
#include "visemelab/reshape/reshape.hpp"
#include "visemelab/reshape/talker_file.hpp"
#include "visemelab/synthesis/parameter_set.hpp"

namespace {

struct Options {
  std::string target, landmarks, output;
};

vl::cli::Action setup(CLI::App& cmd) {
  auto o = std::make_shared<Options>();
  cmd.add_option("--target", o->target, "The target head's surface: .obj, .ply or .off (millimetres; any pose)")->required();
  cmd.add_option("--landmarks", o->landmarks,
                 "The landmarks marked on it (format visemelab.landmarks.v1: mouth_centre, lip corners, upper and lower lip, "
                 "nose_tip, brow, chin, pupils, ears, head_top, back_of_head)")
      ->required();
  cmd.add_option("-o,--output", o->output, "Talker file to write (replaced)")->required();
  cmd.footer(
      "Aligns the target to the canonical head by the landmarks' similarity, registers the features\n"
      "by Shepard interpolation, projects the face onto the target from the head's centre, and\n"
      "moves the lips, mouth and eyes with their landmarks (docs/formats.md \"Talker files\").\n"
      "Refuses missing or unknown landmarks, a target not in millimetres, and a target that is\n"
      "far from star-shaped about the head's centre (naming the landmark nearest the fold).\n\n"
      "Examples:\n"
      "  visemelab reshape --target ann.ply --landmarks ann-landmarks.json -o ann.json\n"
      "  visemelab render --text bin --head ann.json -o out/ann-bin");
  return [o] {
    const vl::ParameterSet set = vl::ParameterSet::load(vl::ParameterSet::bundled_path("baseline"));
    const vl::head::Head canonical(set);
    const vl::reshape::Landmarks marked = vl::reshape::read_landmarks(o->landmarks);
    const vl::reshape::TargetMesh target = vl::reshape::read_target_mesh(o->target);
    const vl::reshape::ReshapeSources sources{o->target, o->landmarks};
    const vl::reshape::ReshapeResult r = vl::reshape::reshape(canonical, target, marked, sources);
    vl::reshape::write_talker(o->output, vl::reshape::talker_from(r, canonical, sources, target.triangle_count()));
    std::cerr << "reshape: " << target.triangle_count() << " target triangles; size " << r.size_ratio
              << " x the canonical head; landmarks " << r.similarity_rms_mm << " mm rms from the similarity, within "
              << r.landmark_max_error_mm << " mm after reshaping; " << r.projected << " of " << r.face_vertices
              << " face vertices projected\n";
    for (const vl::reshape::RegionReport& region : r.not_star_shaped)
      std::cerr << "reshape: not star-shaped near " << region.landmark << ": " << region.folded << " folded and " << region.missed
                << " missed of " << region.face_vertices << " face vertices (stretched over from around them)\n";
    std::cout << o->output << "\n";
    return 0;
  };
}

const vl::cli::Registration reg{"reshape", "Reshape the canonical head to a target head (mesh + landmarks) -> a talker file", setup};

}  // namespace
