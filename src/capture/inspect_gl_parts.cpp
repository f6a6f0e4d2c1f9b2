#include "inspect_gl_parts.h"

#include "capture/inspect.h"

#include "scene/matrix_stack.h"
#include "scene/traverse.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <glm/gtc/type_ptr.hpp>

namespace vkphong::capture {

const char* const kGlUsage =
    " *\n"
    " * The scene as OpenGL 1.x code (docs/cli.md, \"inspect\"). With a GL context current, a\n"
    " * program calls vkphong_clear(), vkphong_camera(width / (double)height), vkphong_lights()\n"
    " * and then vkphong_scene(), which leaves the modelview as it found it. Each draw_<mesh>(material)\n"
    " * the program defines calls vkphong_material(material) and draws the mesh's triangles\n"
    " * in the mesh's own coordinates (vkphong's built-in box: the unit cube at the origin).\n";

std::string cFloat(float x) {
    std::string text = shortestFloat(x);
    if (text.find_first_of(".e") == std::string::npos) text += ".0";
    return text + "f";
}

std::string cFloats(const float* values, std::size_t count) {
    std::string text = "{";
    for (std::size_t i = 0; i < count; ++i) text.append(i > 0 ? ", " : "").append(cFloat(values[i]));
    return text + "}";
}

std::string cComment(const std::string& text) {
    std::string out;
    for (const char c : text) {
        if (c == '\n' || c == '\r') out += ' ';
        else if (c == '/' && !out.empty() && out.back() == '*') out += " /";
        else out += c;
    }
    return out;
}

std::vector<std::string> meshFunctionNames(const scene::Scene& scene) {
    std::vector<std::string> names;
    for (std::size_t m = 0; m < std::max(scene.meshes.size(), scene.meshNames.size()); ++m) {
        std::string name = "draw_";
        for (const char c : m < scene.meshNames.size() ? scene.meshNames[m] : std::string("mesh"))
            name += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
        const std::string base = name;
        for (int k = 2; std::find(names.begin(), names.end(), name) != names.end(); ++k)
            name = base + "_" + std::to_string(k);
        names.push_back(name);
    }
    return names;
}

namespace {

std::string rgba(glm::vec3 c) {
    const float v[4] = {c.r, c.g, c.b, 1.0f};
    return cFloats(v, 4);
}

}  // namespace

std::string materialFunction(const scene::Scene& scene) {
    std::string text = "/* Material `material` (ke, ka, kd as GL's emission, ambient, diffuse). */\n"
                       "void vkphong_material(int material)\n{\n";
    text += "    static const GLfloat black[4] = {0.0f, 0.0f, 0.0f, 1.0f};\n";
    text += "    static const GLfloat k[" + std::to_string(std::max<std::size_t>(scene.materials.size(), 1)) +
            "][3][4] = {\n";
    for (std::size_t m = 0; m < scene.materials.size(); ++m) {
        const scene::Material& k = scene.materials[m];
        text += "        {" + rgba(k.ke) + ", " + rgba(k.ka) + ", " + rgba(k.kd) + "},  /* " + std::to_string(m) +
                " " + cComment(k.name) + " */\n";
    }
    if (scene.materials.empty()) text += "        {{0.0f}}\n";
    text += "    };\n"
            "    glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, k[material][0]);\n"
            "    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, k[material][1]);\n"
            "    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, k[material][2]);\n"
            "    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, black);\n}\n";
    return text;
}

std::string clearFunction(const scene::Scene& scene) {
    const glm::vec3 b = scene.background;
    return "/* The background, and the depth buffer cleared. */\nvoid vkphong_clear(void)\n{\n    glClearColor(" +
           cFloat(b.r) + ", " + cFloat(b.g) + ", " + cFloat(b.b) +
           ", 1.0f);\n    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);\n}\n";
}

std::string cameraFunction(const scene::Camera& c) {
    std::string text = "/* The camera: GL_PROJECTION, then GL_MODELVIEW holding the view, left current. */\n"
                       "void vkphong_camera(double aspect)\n{\n    glMatrixMode(GL_PROJECTION);\n    glLoadIdentity();\n";
    const std::string n = cFloat(c.near), f = cFloat(c.far);
    if (c.projection == scene::Camera::Projection::Orthographic) {
        const std::string h = cFloat(c.height / 2.0f);
        text += "    glOrtho(-" + h + " * aspect, " + h + " * aspect, -" + h + ", " + h + ", " + n + ", " + f + ");\n";
    } else {  // gluPerspective, computed as gl_reference computes it
        const float cot = 1.0f / std::tan(c.fovy * 3.14159265358979f / 360.0f);
        text += "    {   /* gluPerspective(" + shortestFloat(c.fovy) + ", aspect, " + shortestFloat(c.near) + ", " +
                shortestFloat(c.far) + ") */\n";
        text += "        GLfloat p[16] = {0.0f};\n        p[0] = " + cFloat(cot) + " / (GLfloat)aspect;\n";
        text += "        p[5] = " + cFloat(cot) + ";\n        p[10] = " + cFloat((c.far + c.near) / (c.near - c.far)) +
                ";\n        p[11] = -1.0f;\n";
        text += "        p[14] = " + cFloat(2.0f * c.far * c.near / (c.near - c.far)) + ";\n        glLoadMatrixf(p);\n    }\n";
    }
    const glm::mat4 view = scene::lookAt(c.eye, c.center, c.up);
    text += "    glMatrixMode(GL_MODELVIEW);\n";
    text += "    {   /* gluLookAt(" + cComment(cFloats(&c.eye.x, 3) + ", " + cFloats(&c.center.x, 3) + ", " +
            cFloats(&c.up.x, 3)) + ") */\n";
    text += "        static const GLfloat view[16] = " + cFloats(glm::value_ptr(view), 16) +
            ";\n        glLoadMatrixf(view);\n    }\n}\n";
    return text;
}

namespace {

// One light as gl_reference's setLight sets it: diffuse Ld only (La is the light model's).
std::string lightCalls(const scene::Light& l, std::size_t index) {
    const std::string id = "GL_LIGHT0 + " + std::to_string(index);
    const bool positional = l.type != scene::Light::Type::Directional;
    const glm::vec3 p = positional ? l.position : l.toLight;
    const float position[4] = {p.x, p.y, p.z, positional ? 1.0f : 0.0f};  // w = 0: directional
    const bool spot = l.type == scene::Light::Type::Spot;
    const char* kind = spot ? "spot" : positional ? "point" : "directional";
    std::string text = std::string("    {   /* light ") + std::to_string(index) + ": " + kind +
                       (l.followsCamera ? ", in eye space" : "") + " */\n";
    text += "        static const GLfloat black[4] = {0.0f, 0.0f, 0.0f, 1.0f};\n";
    text += "        static const GLfloat position[4] = " + cFloats(position, 4) + ";\n";
    text += "        static const GLfloat diffuse[4] = " + rgba(l.intensity) + ";\n";
    text += "        static const GLfloat direction[3] = " + cFloats(&l.direction.x, 3) + ";\n";
    if (l.followsCamera) text += "        glPushMatrix();\n        glLoadIdentity();\n";
    text += "        glEnable(" + id + ");\n        glLightfv(" + id + ", GL_POSITION, position);\n";
    text += "        glLightfv(" + id + ", GL_DIFFUSE, diffuse);\n        glLightfv(" + id + ", GL_AMBIENT, black);\n";
    text += "        glLightfv(" + id + ", GL_SPECULAR, black);\n";
    text += "        glLightf(" + id + ", GL_CONSTANT_ATTENUATION, " + cFloat(positional ? l.attenuation.x : 1.0f) + ");\n";
    text += "        glLightf(" + id + ", GL_LINEAR_ATTENUATION, " + cFloat(positional ? l.attenuation.y : 0.0f) + ");\n";
    text += "        glLightf(" + id + ", GL_QUADRATIC_ATTENUATION, " + cFloat(positional ? l.attenuation.z : 0.0f) + ");\n";
    text += "        glLightfv(" + id + ", GL_SPOT_DIRECTION, direction);\n";
    text += "        glLightf(" + id + ", GL_SPOT_CUTOFF, " + cFloat(spot ? l.cutoff : 180.0f) + ");\n";
    text += "        glLightf(" + id + ", GL_SPOT_EXPONENT, " + cFloat(spot ? l.exponent : 0.0f) + ");\n";
    if (l.followsCamera) text += "        glPopMatrix();\n";
    return text + "    }\n";
}

}  // namespace

std::string lightsFunction(const scene::Scene& scene, const scene::Pose& pose) {
    std::string text = "/* La and the lights (GL places each by the modelview when it is set: call this after\n"
                       " * vkphong_camera, with the modelview holding the view). */\nvoid vkphong_lights(void)\n{\n";
    text += "    static const GLfloat La[4] = " + rgba(scene.ambient) + ";\n";
    text += "    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, La);\n";
    const std::vector<scene::Light> lights = scene::worldLights(scene, pose.parameters);
    for (std::size_t i = 0; i < lights.size(); ++i) text += lightCalls(lights[i], i);
    return text + "}\n";
}

}  // namespace vkphong::capture
