// `sandbox render`: its options (render/frames/render_command.h).
#include "sandbox/cli/command_options.h"

namespace rasp::cli {

void addRenderCommand(CLI::App& app, RenderOptions& o) {
    CLI::App* cmd = app.add_subcommand("render", "render a run's frames again from the states it saved");
    cmd->footer(
        "Renders from RUN_DIR/frames/states with the run's cameras (RUN_DIR/frames/states/cameras.yaml) or\n"
        "changed ones; writes OUT/CAMERA/frame_*.png, calibration.yaml and OUT/CAMERA.mp4.");
    cmd->add_option("RUN_DIR", o.runDir, "the results folder of a run")->required();
    addOut(*cmd, o.outDir, "output folder (default RUN_DIR/render)");
    cmd->add_option("--cameras", o.camerasFile, "a YAML file with a top-level cameras: list (the scene format)")
        ->type_name("FILE");
    addSets(*cmd, o.overrides, "change a camera key, e.g. --set cameras.0.position=[0.1,-0.2,0.02]");
    cmd->add_option("--camera", o.only, "render only this camera (repeatable)")
        ->type_name("NAME")
        ->allow_extra_args(false)
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
    cmd->add_flag_callback("--no-video", [&o] { o.video = false; }, "no MP4 per camera");
    addQuiet(*cmd, o.quiet);
}

}  // namespace rasp::cli
