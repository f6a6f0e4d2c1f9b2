// A loaded Scene and its node paths as one text, for tests that compare two loads field
// by field: every float by its bits (0 and -0 differ), every mesh, texture and path.
#pragma once

#include "scenefile/node_paths.h"

#include "scene/scene.h"

#include <bit>
#include <cstdint>
#include <cstdio>
#include <string>

namespace vkphong::test {

class SceneText {
public:
    SceneText(const scene::Scene& s, const scenefile::NodePaths& paths) : paths_(paths) {
        out_ = "file " + s.file.string() + "\n";
        camera(s.camera);
        add("background", s.background).add("ambient", s.ambient).add("color", int(s.color));
        for (const scene::Light& l : s.lights) light(l);
        for (const scene::Parameter& p : s.parameters) {
            out_ += "parameter " + p.name;
            add(p.value).add(p.min.value_or(-1.0f)).add(p.min.has_value()).add(p.max.value_or(-1.0f));
            add(p.max.has_value()).add(p.modelNode);
        }
        for (const scene::Material& m : s.materials) material(m);
        for (const scene::Mesh& m : s.meshes) mesh(m);
        for (const std::string& n : s.meshNames) out_ += "mesh name " + n + "\n";
        for (const scene::Texture& t : s.textures) texture(t);
        scenefile::TreePath at;
        node(s.root, at);
        if (s.animation) animation(*s.animation);
        for (const scene::Animation& a : s.modelAnimations) animation(a);
        add("model animation", s.modelAnimation.value_or(999)).add(s.modelAnimations.size());
        add("model cameras", s.modelCameras ? s.modelCameras->size() : 999);
        if (s.modelCameras)
            for (const auto& c : *s.modelCameras) modelCamera(c);
        for (const auto& f : s.inputFiles) out_ += "input " + f.string() + "\n";
        for (const std::string& w : s.loadWarnings) out_ += "warning " + w + "\n";
    }

    const std::string& str() const { return out_; }

private:
    SceneText& add(const char* label) {
        out_.append("\n").append(label);
        return *this;
    }
    SceneText& add(const char* label, auto... values) {
        add(label);
        (add(values), ...);
        return *this;
    }
    SceneText& add(float x) { return word(std::bit_cast<std::uint32_t>(x)); }
    SceneText& add(bool b) { return word(b ? 1 : 0); }
    SceneText& add(int i) { return word(std::uint64_t(std::int64_t(i))); }
    SceneText& add(std::size_t n) { return word(n); }
    SceneText& add(std::uint32_t n) { return word(n); }
    SceneText& add(const glm::vec2& v) { return add(v.x).add(v.y); }
    SceneText& add(const glm::vec3& v) { return add(v.x).add(v.y).add(v.z); }
    SceneText& add(const glm::vec4& v) { return add(v.x).add(v.y).add(v.z).add(v.w); }
    SceneText& add(const glm::mat3& m) { return add(m[0]).add(m[1]).add(m[2]); }
    SceneText& word(std::uint64_t n) {
        out_.append(" ").append(std::to_string(n));  // not " " + ...: GCC 12 warns falsely (-Wrestrict)
        return *this;
    }

    void camera(const scene::Camera& c) {
        add("camera", c.eye, c.center, c.up, c.fovy, c.near, c.far, int(c.projection), c.height, c.fit);
    }

    void light(const scene::Light& l) {
        add("light", int(l.type), l.toLight, l.intensity, l.position, l.direction, l.cutoff, l.exponent);
        add(l.attenuation).add(l.followsCamera);
    }

    void map(const char* label, const scene::TextureMap& m) { add(label, m.texture, m.texCoord, m.uvTransform, m.strength); }

    void material(const scene::Material& m) {
        out_ += "\nmaterial " + m.name;
        add(m.ke).add(m.ka).add(m.kd).add(m.ks).add(m.shininess).add(m.kaFollowsKd).add(m.alpha);
        add(int(m.alphaMode)).add(m.alphaCutoff);
        if (m.texture) map("texture", *m.texture);
        if (m.emissiveMap) map("emissive", *m.emissiveMap);
        if (m.occlusionMap) map("occlusion", *m.occlusionMap);
        if (m.normalMap) map("normal", *m.normalMap);
        if (m.metallicRoughness) {
            map("metallic roughness", m.metallicRoughness->map);
            add(m.metallicRoughness->base).add(m.metallicRoughness->metallic).add(m.metallicRoughness->roughness);
        }
    }

    void mesh(const scene::Mesh& m) {
        add("mesh", int(m.primitive), m.twoSided, m.vertices.size(), m.indices.size());
        for (const scene::Vertex& v : m.vertices) add(v.position).add(v.normal).add(v.uv).add(v.color).add(v.tangent).add(v.uv1);
        for (const std::uint32_t i : m.indices) add(i);
    }

    void texture(const scene::Texture& t) {
        out_ += "\ntexture " + t.name;
        add(t.width).add(t.height).add(t.srgb).add(int(t.sampler.wrapU)).add(int(t.sampler.wrapV));
        add(int(t.sampler.mag)).add(int(t.sampler.min)).add(t.sampler.mipmaps).add(int(t.sampler.betweenLevels));
        out_.append(t.rgba.begin(), t.rgba.end());
    }

    void transform(const scene::Transform& t) {
        for (const scene::TransformOp& op : t) {
            add("op", int(op.kind));
            for (const scene::Value& v : op.vector) value(v);
            value(op.angle);
            for (const scene::Value& v : op.matrix) value(v);
        }
    }

    void value(const scene::Value& v) { add(v.number).add(v.parameter.value_or(999999)).add(v.parameter.has_value()).add(v.negate); }

    void node(const scene::Node& n, scenefile::TreePath& at) {
        out_ += "\nnode " + n.name + " at " + paths_.of(at).text();
        transform(n.transform);
        for (const scene::Geometry& g : n.geometry) {
            add("geometry", g.mesh, g.material);
            transform(g.transform);
        }
        for (const scene::Light& l : n.lights) light(l);
        for (std::size_t i = 0; i < n.children.size(); ++i) {
            at.push_back(i);
            node(n.children[i], at);
            at.pop_back();
        }
    }

    void animation(const scene::Animation& a) {
        out_ += "\nanimation " + a.name;
        add(a.duration).add(a.loop);
        for (const scene::Track& t : a.tracks) {
            add("track", t.parameter, int(t.interpolation));
            for (const glm::vec2& k : t.keys) add(k);
        }
        for (const scene::Channel& c : a.channels) {
            out_ += "\nchannel " + c.target;
            add(c.parameter).add(c.width).add(c.rotation).add(int(c.interpolation));
            for (const float t : c.times) add(t);
            for (const float v : c.values) add(v);
        }
    }

    void modelCamera(const std::optional<scene::ImportedCamera>& c) {
        if (!c) return void(add("no camera"));
        out_ += "\ncamera " + c->node;
        for (const std::size_t i : c->nodePath) add(i);
        add(c->orthographic).add(c->fovy).add(c->height).add(c->near).add(c->far.value_or(-1.0f)).add(c->far.has_value());
    }

    const scenefile::NodePaths& paths_;
    std::string out_;
};

inline std::string sceneText(const scene::Scene& s, const scenefile::NodePaths& paths) { return SceneText(s, paths).str(); }

}  // namespace vkphong::test
