// inspect --format gl: the scene as a C translation unit of OpenGL 1.x calls
// (docs/cli.md, "inspect"): vkphong_scene() is the traversal, one glPushMatrix per node
// and per geometry with its own transform, each operation as its gl call, a
// draw_<mesh>(material) per geometry; vkphong_camera, vkphong_lights and
// vkphong_material set up the rest as tests/glref/gl_reference.cpp does, so a small
// harness can draw it (tests/glref/inspect_harness.c).
#include "capture/inspect.h"

#include "inspect_gl_parts.h"
#include "inspect_names.h"

#include "scene/draw_names.h"

#include <map>
#include <utility>

namespace vkphong::capture {
namespace {

std::string call(const char* name, const std::vector<scene::TraceArgument>& args, std::size_t from,
                 std::size_t count) {
    std::string text = std::string(name) + "(";
    for (std::size_t i = from; i < from + count; ++i) text.append(i > from ? ", " : "").append(cFloat(args[i].value));
    return text + ");";
}

// The parameters an operation reads, as a comment: " /* theta=30 */".
std::string readComment(const scene::Scene& scene, const scene::TraceOp& op) {
    std::string text;
    for (const scene::TraceArgument& a : op.arguments)
        if (a.parameter) text.append(text.empty() ? "" : " ").append(argumentText(scene, a));
    return text.empty() ? "" : "  /* " + text + " */";
}

std::string opCall(const scene::Scene& scene, const scene::TraceOp& op) {
    const auto& a = op.arguments;
    switch (op.kind) {
    case scene::TransformOp::Kind::Translate: return call("glTranslatef", a, 0, 3) + readComment(scene, op);
    case scene::TransformOp::Kind::Rotate: return call("glRotatef", a, 0, 4) + readComment(scene, op);
    case scene::TransformOp::Kind::Scale: return call("glScalef", a, 0, 3) + readComment(scene, op);
    case scene::TransformOp::Kind::Matrix:
    case scene::TransformOp::Kind::Quaternion: break;
    }
    // A matrix as written, a quaternion as the rotation matrix it is (normalised): column-major, GL's order.
    std::string text = "{ static const GLfloat m[16] = " + cFloats(&op.matrix[0][0], 16) + "; glMultMatrixf(m); }";
    const std::string what = op.kind == scene::TransformOp::Kind::Quaternion ? "quaternion(" : "";
    if (what.empty()) return text + readComment(scene, op);
    std::string args;
    for (std::size_t i = 0; i < a.size(); ++i) args.append(i > 0 ? ", " : "").append(argumentText(scene, a[i]));
    return text + "  /* " + what + args + ") */";
}

std::string sceneFunction(const Inspected& in, const std::vector<std::string>& functions) {
    using Kind = scene::TraceEvent::Kind;
    const std::vector<std::string> paths = scene::nodePaths(in.scene.root);
    std::string text = "/* The traversal: what the lecture's code does for this tree. */\nvoid vkphong_scene(void)\n{\n";
    std::string entered;
    for (const scene::TraceEvent& e : in.trace.events) {
        const std::string pad(4 + 2 * e.depth, ' ');
        switch (e.kind) {
        case Kind::EnterNode: entered = "  /* " + cComment(paths.at(e.node)) + " */"; break;
        case Kind::Push:  // at the indent of what holds it
            text += std::string(2 + 2 * e.depth, ' ') + "glPushMatrix();" + std::exchange(entered, "") + "\n";
            break;
        case Kind::Op: text += pad + opCall(in.scene, e.op) + "\n"; break;
        case Kind::Draw: {
            const scene::DrawNames names = scene::drawNames(in.scene, paths, e.draw);
            text += pad + functions.at(e.draw.mesh) + "(" + std::to_string(e.draw.material) + ");  /* " +
                    cComment(names.material) + ", depth " + std::to_string(e.depth) + " */\n";
            break;
        }
        case Kind::Pop: text += pad + "glPopMatrix();\n"; break;
        case Kind::LeaveNode: break;
        }
    }
    return text + "}\n";
}

// The meshes the draws use, by index: each one's function name, unique.
std::map<std::uint32_t, std::string> usedMeshes(const Inspected& in, std::vector<std::string>& functions) {
    std::map<std::uint32_t, std::string> used;
    functions = meshFunctionNames(in.scene);
    for (const scene::TraceEvent& e : in.trace.events)
        if (e.kind == scene::TraceEvent::Kind::Draw) used[e.draw.mesh] = functions.at(e.draw.mesh);
    return used;
}

std::string header(const Inspected& in, const std::map<std::uint32_t, std::string>& used) {
    std::string text = "/* vkphong inspect --format gl " + cComment(in.scene.file.string()) + "\n";
    if (!in.scene.parameters.empty()) text += " * parameters: " + cComment(parameterList(in.scene, in.pose)) + "\n";
    if (in.scene.animation) text += " * time: " + shortestFloat(in.pose.time) + " s\n";
    text += kGlUsage;
    text += " *\n * meshes (the program defines each function):\n";
    for (const auto& [mesh, function] : used) {
        const std::string name = mesh < in.scene.meshNames.size() ? in.scene.meshNames[mesh] : "";
        text += " *   " + function + "  \"" + cComment(name) + "\"\n";
    }
    text += " * materials (draw_*'s argument):\n";
    for (std::size_t m = 0; m < in.scene.materials.size(); ++m)
        text += " *   " + std::to_string(m) + "  \"" + cComment(in.scene.materials[m].name) + "\"\n";
    text += " */\n#include <GL/gl.h>\n\n";
    for (const auto& [mesh, function] : used) text += "void " + function + "(int material);\n";
    return text + "\n";
}

}  // namespace

std::string inspectGl(const Inspected& in) {
    std::vector<std::string> functions;
    const std::map<std::uint32_t, std::string> used = usedMeshes(in, functions);
    return header(in, used) + materialFunction(in.scene) + "\n" + clearFunction(in.scene) + "\n" + cameraFunction(in.pose.camera) + "\n" +
           lightsFunction(in.scene, in.pose) + "\n" + sceneFunction(in, functions);
}

}  // namespace vkphong::capture
