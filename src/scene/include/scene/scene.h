// The scene as the loader reads it (docs/scene_format.md): a tree whose edges hold
// transforms and whose nodes hold geometry, plus parameters, materials, lights and
// the camera. Plain data; no Vulkan.
#pragma once

#include "scene/color_encoding.h"
#include "scene/limits.h"
#include "scene/matrix_values.h"
#include "scene/mesh.h"
#include "scene/texture.h"

#include <array>
#include <cstdint>
#include <filesystem>
#include <glm/glm.hpp>
#include <optional>
#include <string>
#include <vector>

namespace vkphong::scene {

// A number, or a parameter (by index into Scene::parameters) optionally negated.
struct Value {
    float number = 0.0f;
    std::optional<std::uint32_t> parameter;
    bool negate = false;
};

struct TransformOp {
    // Quaternion: a glTF node's rotation (x, y, z, w) where an animation drives it, as a
    // quaternion so that it can be interpolated as one (slerp); normalised where applied,
    // the identity when all four are 0.
    enum class Kind { Translate, Rotate, Scale, Matrix, Quaternion };
    Kind kind = Kind::Translate;
    std::array<Value, 3> vector{};   // translate, scale: x y z; rotate: the axis; quaternion: x y z
    Value angle{};                   // rotate: degrees; quaternion: w
    MatrixValues<Value> matrix{};    // matrix: column-major (out of line: held by matrices alone)
};
using Transform = std::vector<TransformOp>;

struct Parameter {
    std::string name;
    float value = 0.0f;  // the file's value: where a Pose starts (pose.h)
    std::optional<float> min, max;
    // A glTF node's translation, rotation or scale component that an animation drives
    // (glTF animation): the viewer lists these apart from the scene's own.
    bool modelNode = false;

    // `v` clamped to [min, max] where the parameter has them: the one clamp of --set,
    // the animation tracks and the viewer's sliders.
    float clamped(float v) const;
};

// A texture as a material samples it (glTF's textureInfo).
struct TextureMap {
    std::uint32_t texture = 0;   // index into Scene::textures
    std::uint32_t texCoord = 0;  // 0: Vertex::uv (TEXCOORD_0), 1: Vertex::uv1
    // KHR_texture_transform: the uv the map is sampled at is uvTransform * (uv, 1), its
    // translation * rotation * scale (glTF's order); the identity without the extension.
    glm::mat3 uvTransform{1.0f};
    // normalTexture.scale (the normal's xy scaled), occlusionTexture.strength (how much
    // of the occlusion applies); 1 for the other maps.
    float strength = 1.0f;
    bool operator==(const TextureMap&) const = default;
};

// How a material's alpha (baseColorFactor's a times the texel's and the vertex's)
// applies (glTF's alphaMode): ignored, a cutoff, or blended over what is behind.
enum class AlphaMode { Opaque, Mask, Blend };

// glTF's metallic-roughness factors, kept with their texture (G roughness, B metallic)
// so ks, n and kd follow it per texel by the formulas import/gltf/gltf_material.cpp
// uses for the factors alone.
struct MetallicRoughness {
    TextureMap map;
    glm::vec3 base{1.0f};  // baseColorFactor's rgb
    float metallic = 1.0f, roughness = 1.0f;
};

struct Material {
    std::string name;
    glm::vec3 ke{0.0f}, ka{0.0f}, kd{0.0f};
    glm::vec3 ks{0.0f};     // specular (project addition), default 0
    float shininess = 1.0f;  // specular exponent n, default 1
    // A colour texture: kd is kd * texel * vertex colour, and so is ka when kaFollowsKd
    // (an imported material's ka is its kd unless a scene sets it).
    std::optional<TextureMap> texture;
    bool kaFollowsKd = false;
    // Material maps (glTF; docs/scene_format.md, "Material maps"), each a factor of one
    // term of the equation: emissive scales ke, occlusion scales ka La, normal turns N,
    // metallicRoughness sets ks, n and kd per texel.
    std::optional<TextureMap> emissiveMap, occlusionMap, normalMap;
    std::optional<MetallicRoughness> metallicRoughness;
    float alpha = 1.0f;  // baseColorFactor's a
    AlphaMode alphaMode = AlphaMode::Opaque;
    float alphaCutoff = 0.5f;  // Mask: fragments with alpha below it are discarded
};

// OpenGL's fixed-function lights (GL 2.1, section 2.14.1; docs/scene_format.md, "Point
// and spot lights"). Positions and directions are in the frame of what holds the
// light: world space for the scene's lights, the node's frame for a node's.
// GL's spot cutoff for a light with no cone: only this value above 90 degrees is allowed.
inline constexpr float kNoCone = 180.0f;

struct Light {
    enum class Type { Directional, Point, Spot };
    Type type = Type::Directional;
    glm::vec3 toLight{0.0f, 0.0f, 1.0f};  // directional: unit vector towards the light
    glm::vec3 intensity{1.0f};            // Ld: finite, non-negative, may exceed 1
    glm::vec3 position{0.0f};             // point, spot
    glm::vec3 direction{0.0f, 0.0f, -1.0f};  // spot: unit vector D the cone points along
    float cutoff = kNoCone;                  // spot: degrees, 0..90, or kNoCone
    float exponent = 0.0f;                   // spot: 0..128
    glm::vec3 attenuation{1.0f, 0.0f, 0.0f};  // k0, k1, k2: att = 1 / (k0 + k1 d + k2 d^2)
    // A light of the camera light kit (a model file seen alone): toLight, position and
    // direction are in eye space, placed in world space from each frame's view matrix
    // (render::prepareFrame), so the light moves with the camera.
    bool followsCamera = false;
};

// "directional", "point" or "spot": a light type as the scene format writes it.
const char* lightTypeName(Light::Type type);

struct Camera {
    // gluPerspective(fovy, ...), or glOrtho with a view volume `height` high, as wide as
    // the image's aspect makes it, centred on the view axis (fovy then unused).
    enum class Projection { Perspective, Orthographic };
    glm::vec3 eye{0.0f, 0.0f, 5.0f}, center{0.0f}, up{0.0f, 1.0f, 0.0f};
    float fovy = 45.0f, near = 0.1f, far = 100.0f;
    Projection projection = Projection::Perspective;
    float height = 2.0f;  // orthographic: the view volume's vertical extent (world units)
    // Fitted to what the scene draws ("fit": true, or a model file as the scene), here at
    // aspect 1: a program that knows the image's aspect fits it again (camera_fit.h).
    bool fit = false;
};

struct Geometry {
    std::uint32_t mesh = 0;      // index into Scene::meshes
    std::uint32_t material = 0;  // index into Scene::materials
    Transform transform;         // local to this geometry, not inherited
};

struct Node {
    std::string name;
    Transform transform;  // the edge from the parent
    std::vector<Geometry> geometry;
    std::vector<Light> lights;  // placed by the node's matrix every frame (a lamp on the arm)
    std::vector<Node> children;
};

// A parameter driven over time t in seconds (docs/scene_format.md, "Animation").
struct Track {
    enum class Interpolation { Step, Linear, Cubic };  // cubic: Catmull-Rom
    std::uint32_t parameter = 0;  // index into Scene::parameters
    Interpolation interpolation = Interpolation::Linear;
    std::vector<glm::vec2> keys;  // (time, value), times strictly increasing, at least one
};

// A glTF animation channel (docs/scene_format.md, "glTF animation"): keyframes of a node's
// translation, rotation or scale, driving `width` consecutive parameters the node's
// transform reads (3: x y z; 4: a quaternion x y z w).
struct Channel {
    // glTF's: Step holds each key's value; Linear is a straight line between keys, or
    // slerp for a rotation; CubicSpline is the Hermite curve through the keys with the
    // file's tangents.
    enum class Interpolation { Step, Linear, CubicSpline };
    std::uint32_t parameter = 0;  // the first of the `width` parameters, Scene::parameters
    std::uint32_t width = 3;
    bool rotation = false;  // a unit quaternion: slerp between keys, results normalised
    Interpolation interpolation = Interpolation::Linear;
    std::vector<float> times;   // seconds, increasing, at least one
    // `width` floats per key; CubicSpline: in-tangent, value, out-tangent per key (3 width).
    std::vector<float> values;
    std::string target;  // "nodes[3].rotation", for messages
};

struct Animation {
    float duration = 0.0f;  // where a looping animation wraps; the last key's time unless given
    bool loop = false;
    std::vector<Track> tracks;  // in file order
    std::vector<Channel> channels;  // a glTF animation's, in file order
    std::string name;  // a glTF animation's name, or "animations[N]"; empty for a scene file's
};

// A glTF camera and the first node of the model's scene that carries it.
struct ImportedCamera {
    std::vector<std::size_t> nodePath;  // child indices to that node (from where, the holder says)
    bool orthographic = false;
    float fovy = 45.0f;    // degrees (yfov); perspective only
    float height = 2.0f;   // 2 * ymag; orthographic only (xmag is left to the image's aspect)
    float near = 0.1f;
    std::optional<float> far;  // none: infinite
    std::string node;          // "nodes[K]", the glTF node that places it, for messages
};

struct Scene {
    Camera camera;
    glm::vec3 background{0.0f};
    glm::vec3 ambient{0.0f};  // La
    // "color" (a scene file, default linear); a model file seen alone is srgb. The
    // command line's --color overrides it (docs/scene_format.md, "Colour encoding").
    ColorEncoding color = ColorEncoding::Linear;
    std::vector<Light> lights;          // lighting.lights, in world space; nodes hold more
    std::vector<Parameter> parameters;  // in file order
    std::vector<Material> materials;    // in file order
    std::vector<Mesh> meshes;           // each distinct mesh once, in first-use order
    std::vector<std::string> meshNames; // "box", ... or the obj path as written
    std::vector<Texture> textures;      // what materials' `texture` indexes
    Node root;
    std::optional<Animation> animation;
    // The cameras of the scene's first imported model in file order, or of the model when
    // the scene is a model file, by glTF index, nodePath from the root (root.children[..]);
    // none where no node carries one. No value: no model. "camera": {"gltf": N} and
    // --gltf-camera N choose from these (model_camera.h).
    std::optional<std::vector<std::optional<ImportedCamera>>> modelCameras;
    // The glTF animations of the model when the scene is a model file, or of the scene's
    // first imported model, by index, their channels driving the parameters the import
    // made of the animated nodes' translation, rotation and scale. `animation` holds one
    // of them (merged into the scene file's own, if any) where modelAnimation says;
    // --animation N and an import's "animation" choose (scene/model_animation.h).
    std::vector<Animation> modelAnimations;
    std::optional<std::size_t> modelAnimation;
    std::filesystem::path file;  // the scene file as named to the loader; messages start with it
    // The files the scene was read from, each once: the scene file (unless parsed from
    // text), then each OBJ and each imported model followed by its buffers and images,
    // in first-use order, as opened (relative to the working directory). A viewer
    // watches these to reload when one changes.
    std::vector<std::filesystem::path> inputFiles;
    // What loading found worth a warning, once each, "FILE: PATH: what", in file order:
    // an imported model's skipped primitives, skins, morph targets, repaired normals.
    // (singularTransformWarnings adds those that depend on the parameters' values.)
    std::vector<std::string> loadWarnings;

    // The file's parameter values, in Scene::parameters order.
    std::vector<float> parameterValues() const;
};

}  // namespace vkphong::scene
