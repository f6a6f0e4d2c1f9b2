#include "gl_reference.h"

#include "scene/matrix_stack.h"
#include "scene/traverse.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <glm/gtc/type_ptr.hpp>
#include <memory>
#include <stdexcept>

#include <GL/osmesa.h>

namespace vkphong::test {
namespace {

// The classic gluPerspective: OpenGL clip space (depth -1..1, +y up, no flip).
glm::mat4 gluPerspective(float fovyDegrees, float aspect, float near, float far) {
    const float f = 1.0f / std::tan(fovyDegrees * 3.14159265358979f / 360.0f);
    glm::mat4 m(0.0f);
    m[0][0] = f / aspect;
    m[1][1] = f;
    m[2][2] = (far + near) / (near - far);
    m[3][2] = 2.0f * far * near / (near - far);
    m[2][3] = -1.0f;
    return m;
}

void setRgb(GLenum face, GLenum what, glm::vec3 c) {
    const GLfloat v[4] = {c.r, c.g, c.b, 1.0f};
    glMaterialfv(face, what, v);
}

void setLightRgb(GLenum light, GLenum what, glm::vec3 c) {
    const GLfloat v[4] = {c.r, c.g, c.b, 1.0f};
    glLightfv(light, what, v);
}

// One light of scene::worldLights as GL 2.1 section 2.14.1 defines it. Only the diffuse
// colour is set: vkphong's ambient is the scene's La (GL_LIGHT_MODEL_AMBIENT).
void setLight(GLenum light, const scene::Light& l) {
    const GLfloat black[4] = {0.0f, 0.0f, 0.0f, 1.0f};
    const bool positional = l.type != scene::Light::Type::Directional;
    const glm::vec3 p = positional ? l.position : l.toLight;
    const GLfloat position[4] = {p.x, p.y, p.z, positional ? 1.0f : 0.0f};  // w = 0: directional
    glEnable(light);
    glLightfv(light, GL_POSITION, position);
    setLightRgb(light, GL_DIFFUSE, l.intensity);
    glLightfv(light, GL_AMBIENT, black);
    glLightfv(light, GL_SPECULAR, black);
    glLightf(light, GL_CONSTANT_ATTENUATION, positional ? l.attenuation.x : 1.0f);
    glLightf(light, GL_LINEAR_ATTENUATION, positional ? l.attenuation.y : 0.0f);
    glLightf(light, GL_QUADRATIC_ATTENUATION, positional ? l.attenuation.z : 0.0f);
    const bool spot = l.type == scene::Light::Type::Spot;
    const GLfloat direction[3] = {l.direction.x, l.direction.y, l.direction.z};
    glLightfv(light, GL_SPOT_DIRECTION, direction);
    glLightf(light, GL_SPOT_CUTOFF, spot ? l.cutoff : 180.0f);
    glLightf(light, GL_SPOT_EXPONENT, spot ? l.exponent : 0.0f);
}

GLint glFilter(scene::Filter f) { return f == scene::Filter::Nearest ? GL_NEAREST : GL_LINEAR; }

GLint glWrap(scene::Wrap w) {
    switch (w) {
    case scene::Wrap::ClampToEdge: return GL_CLAMP_TO_EDGE;
    case scene::Wrap::MirroredRepeat: return GL_MIRRORED_REPEAT;
    case scene::Wrap::Repeat: break;
    }
    return GL_REPEAT;
}

// The material's colour texture as fixed-function GL applies it: the texels as stored
// (a linear scene samples them so), GL_MODULATE over the lit colour, the scene's
// filters and wraps. Level 0 only: a mip chain is refused rather than approximated.
void bindTexture(const scene::Scene& scene, const scene::Material& m) {
    if (!m.texture) {
        glDisable(GL_TEXTURE_2D);
        return;
    }
    const scene::Texture& t = scene.textures.at(m.texture->texture);
    if (t.sampler.mipmaps) throw std::runtime_error(t.name + ": the GL reference draws no mipmaps");
    glEnable(GL_TEXTURE_2D);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, glFilter(t.sampler.mag));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, glFilter(t.sampler.min));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, glWrap(t.sampler.wrapU));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, glWrap(t.sampler.wrapV));
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    // Row 0 of the upload is t = 0: the image's top row, where scene uv (u, 0) samples.
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, GLsizei(t.width), GLsizei(t.height), 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 t.rgba.data());
}

struct ContextDeleter {
    void operator()(osmesa_context* c) const {
        OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);  // not current while destroyed
        OSMesaDestroyContext(c);
    }
};

}  // namespace

std::vector<std::uint8_t> renderFixedFunctionGl(const scene::Scene& scene, std::uint32_t width,
                                                std::uint32_t height) {
    std::unique_ptr<osmesa_context, ContextDeleter> context(OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr));
    if (!context) throw std::runtime_error("OSMesaCreateContextExt failed");
    std::vector<std::uint8_t> bottomUp(std::size_t(width) * height * 4);
    if (!OSMesaMakeCurrent(context.get(), bottomUp.data(), GL_UNSIGNED_BYTE, GLsizei(width), GLsizei(height)))
        throw std::runtime_error("OSMesaMakeCurrent failed");

    const scene::Camera& cam = scene.camera;
    glViewport(0, 0, GLsizei(width), GLsizei(height));
    glClearColor(scene.background.r, scene.background.g, scene.background.b, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glEnable(GL_LIGHTING);
    glEnable(GL_NORMALIZE);  // scaled boxes: GL's normal matrix keeps N perpendicular, not unit

    glMatrixMode(GL_PROJECTION);
    glLoadMatrixf(glm::value_ptr(gluPerspective(cam.fovy, float(width) / float(height), cam.near, cam.far)));

    // Lights are placed while the modelview holds only the view: GL transforms GL_POSITION
    // (w = 1: by the whole modelview) and GL_SPOT_DIRECTION (by its upper 3x3) at the time
    // of glLightfv, so world-space lights stay fixed in world space.
    const glm::mat4 view = scene::lookAt(cam.eye, cam.center, cam.up);
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixf(glm::value_ptr(view));
    const GLfloat black[4] = {0.0f, 0.0f, 0.0f, 1.0f};
    const GLfloat ambient[4] = {scene.ambient.r, scene.ambient.g, scene.ambient.b, 1.0f};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
    const std::vector<scene::Light> lights = scene::worldLights(scene, scene.parameterValues());
    GLint maxLights = 0;
    glGetIntegerv(GL_MAX_LIGHTS, &maxLights);
    if (lights.size() > std::size_t(maxLights)) throw std::runtime_error("more lights than GL_MAX_LIGHTS");
    for (std::size_t i = 0; i < lights.size(); ++i) setLight(GLenum(GL_LIGHT0 + i), lights[i]);
    // Flat per-face normals and directional lights make every vertex of a face the same
    // colour; GL_SMOOTH would interpolate that constant with +-1/255 rounding noise. A
    // positional light varies across a face: GL lights each vertex and interpolates.
    const bool positional = std::any_of(lights.begin(), lights.end(), [](const scene::Light& l) {
        return l.type != scene::Light::Type::Directional;
    });
    glShadeModel(positional ? GL_SMOOTH : GL_FLAT);

    scene::MatrixStack stack;
    for (const scene::Draw& draw : scene::traverse(scene, scene.parameterValues(), stack)) {
        const scene::Mesh& mesh = scene.meshes.at(draw.mesh);
        const scene::Material& m = scene.materials.at(draw.material);
        setRgb(GL_FRONT_AND_BACK, GL_EMISSION, m.ke);
        setRgb(GL_FRONT_AND_BACK, GL_AMBIENT, m.ka);
        setRgb(GL_FRONT_AND_BACK, GL_DIFFUSE, m.kd);
        glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, black);
        bindTexture(scene, m);

        // A closed mesh is culled from behind; a mirroring model matrix reverses the
        // winding, which GL leaves to the program (decided here from det, not Draw::mirrored).
        if (mesh.twoSided) {
            glDisable(GL_CULL_FACE);
        } else {
            glEnable(GL_CULL_FACE);
            glFrontFace(glm::determinant(glm::mat3(draw.model)) < 0.0f ? GL_CW : GL_CCW);
        }
        glLoadMatrixf(glm::value_ptr(view));
        glMultMatrixf(glm::value_ptr(draw.model));  // GL derives its own normal matrix
        glBegin(GL_TRIANGLES);
        for (std::uint32_t index : mesh.indices) {
            const scene::Vertex& v = mesh.vertices.at(index);
            glNormal3f(v.normal.x, v.normal.y, v.normal.z);
            glTexCoord2f(v.uv.x, v.uv.y);
            glVertex3f(v.position.x, v.position.y, v.position.z);
        }
        glEnd();
    }
    glFinish();
    if (glGetError() != GL_NO_ERROR) throw std::runtime_error("OpenGL reported an error");

    // GL's window origin is bottom-left: flip to top row first.
    std::vector<std::uint8_t> topDown(bottomUp.size());
    const std::size_t row = std::size_t(width) * 4;
    for (std::uint32_t y = 0; y < height; ++y)
        std::memcpy(topDown.data() + y * row, bottomUp.data() + (height - 1 - y) * row, row);
    return topDown;
}

}  // namespace vkphong::test
