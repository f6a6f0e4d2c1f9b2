#include "common_options.h"

#include "cli_checks.h"

#include "capture/errors.h"
#include "image/image_limits.h"

#include <string>

using namespace vkphong::capture;

namespace vkphong::app {

void addRenderOptions(CLI::App& cmd, RenderOptions& o) {
    cmd.add_option("scene", o.scene, "Scene file (vkphong-scene/1 JSON) or model; none: --frag over the whole image")
        ->check(CLI::ExistingFile);
    cmd.add_option("--width", o.width, "Image width in pixels")->check(integerIn(1, vkphong::image::kMaxImageSide));
    cmd.add_option("--height", o.height, "Image height in pixels")->check(integerIn(1, vkphong::image::kMaxImageSide));
    cmd.add_option("--set", o.assignments, "Override a scene parameter: NAME=VALUE (clamped to min/max)")
        ->allow_extra_args(false)
        ->default_str("");  // shown without "=[]"
    cmd.add_option("--time", o.time, "Animation time in seconds: tracked parameters take their values there, before --set")
        ->check(CLI::Number)
        ->default_str("0");
    cmd.add_option("--shading", o.shading, "Shading mode: emissive, ambient, diffuse, phong, blinn");
    cmd.add_option("--interpolation", o.interpolation, "Where lighting is computed: flat, gouraud, phong (per fragment)");
    cmd.add_option("--term", o.term, "Show one term only: ke, ambient, diffuse, specular (default all)");
    cmd.add_option("--color", o.color,
                   "Colour encoding: linear (textures as stored, the image holds I as computed) or srgb (colour "
                   "textures decoded, the image sRGB-encoded); default the scene's: srgb for a model file, else "
                   "its \"color\" (linear)")
        ->type_name("ENCODING");
    cmd.add_option("--vert", o.vert, "Custom vertex shader (GLSL, compiled at start)")->check(CLI::ExistingFile);
    cmd.add_option("--frag", o.frag, "Custom fragment shader (GLSL, compiled at start); with no SCENE, the whole image")
        ->check(CLI::ExistingFile);
    cmd.add_option("--post", o.post, "Post-processing pass: a fragment shader over the lit image (postColor, postDepth)")
        ->check(CLI::ExistingFile)
        ->type_name("P.frag");
    cmd.add_option("--uniform", o.uniforms, "Set a member of the shaders' Params block: NAME=VALUE (a vector: X,Y,Z)")
        ->type_name("NAME=VALUE")
        ->allow_extra_args(false)
        ->default_str("");
    cmd.add_option("--texture", o.textures,
                   "Bind an image to the shaders' sampler2D NAME: NAME=FILE.png, sampled as stored, or "
                   "NAME=FILE.png:srgb, decoded from sRGB")
        ->type_name("NAME=FILE")
        ->allow_extra_args(false)
        ->default_str("");
    cmd.add_option("--device", o.device, "Vulkan device: an index or whole words of a name, as `vkphong info` lists them");
    cmd.add_option("--samples", o.samples, "Multisample count (1 = none)")->check(integerIn(1, 64));
    cmd.add_option("--gltf-camera", o.gltfCamera,
                   "Start from camera N of the model (a model file, or the scene's first import), placed by its "
                   "node after --set; the options below then change it")
        ->type_name("N");
    cmd.add_option("--animation", o.animation,
                   "Play glTF animation N of the model (a model file, or the scene's first import) in place of "
                   "the one it plays (a model file: its first)")
        ->type_name("N");
    cmd.add_option("--eye", o.eye, "Camera eye X,Y,Z (replaces the scene's)");
    cmd.add_option("--center", o.center, "Camera centre X,Y,Z, the point looked at");
    cmd.add_option("--up", o.up, "Camera up X,Y,Z");
    cmd.add_option("--fovy", o.fovy, "Vertical field of view in degrees");
    cmd.add_option("--ortho", o.ortho,
                   "Orthographic projection (glOrtho) with a view HEIGHT units high, as wide as the image's aspect "
                   "makes it; not with --fovy")
        ->type_name("HEIGHT");
    cmd.add_flag("--fit", o.fit,
                 "Fit the camera to what is drawn (after --set), looking from its direction after the options above");
    cmd.add_flag("--validate", o.validate, "Enable the Khronos validation layer; any message fails the run");
}

void checkSceneOrShader(const RenderOptions& o) {
    if (!o.scene.empty()) return;
    if (o.frag.empty())
        throw UsageError("a SCENE file is required (or --frag F.frag alone: a shader drawn over the whole image)");
    const auto refuse = [](bool given, const char* option, const char* why) {
        if (given) throw UsageError(std::string(option) + ": not without a scene (" + why + ")");
    };
    const char* noCamera = "the --frag shader is drawn over the whole image, seen through no camera";
    refuse(!o.post.empty(), "--post", "the --frag shader is the image; write the effect into it");
    refuse(!o.vert.empty(), "--vert", "a full-screen triangle runs the --frag shader");
    refuse(!o.assignments.empty(), "--set", "there are no scene parameters");
    refuse(!o.eye.empty(), "--eye", noCamera);
    refuse(!o.center.empty(), "--center", noCamera);
    refuse(!o.up.empty(), "--up", noCamera);
    refuse(o.fovy.has_value(), "--fovy", noCamera);
    refuse(o.ortho.has_value(), "--ortho", noCamera);
    refuse(o.fit, "--fit", noCamera);
    refuse(o.gltfCamera.has_value(), "--gltf-camera", noCamera);
    refuse(o.animation.has_value(), "--animation", "there is no model to animate");
}

void addConfineOption(CLI::App& cmd, std::filesystem::path& folder) {
    cmd.add_option("--confine", folder,
                   "Read no file outside DIR (after symlinks): for models one does not trust; default "
                   "VKPHONG_CONFINE, else unconfined")
        ->type_name("DIR");
}

std::vector<CLI::Option*> addCompareRule(CLI::App& cmd, image::CompareRule& rule) {
    return {cmd.add_option("--tolerance", rule.tolerance, "A channel may differ by this much (0..255)")
                ->check(integerIn(0, 255)),
            cmd.add_option("--max-fraction", rule.maxFraction,
                           "The fraction of pixels (0..1) that may differ by more than the tolerance")
                ->check(numberIn(0.0, 1.0))};
}

}  // namespace vkphong::app
