// probe --format text (docs/cli.md, "probe"): the pixel's equation as a student writes
// it, one term per line with its value per channel, then the sum, the clamp and the byte.
#include "capture/probe.h"

#include <cmath>
#include <cstdio>

namespace vkphong::capture {
namespace {

std::string format(const char* pattern, auto... values) {
    char text[256];
    std::snprintf(text, sizeof text, pattern, values...);
    return text;
}

// What "%.4f" shows as 0.0000, shown without the minus sign a tiny negative value
// (-1.9e-08 from a rotation's rounding) would give it.
double tidy(float value) { return std::fabs(value) < 5e-5f ? 0.0 : double(value); }

std::string point(glm::vec3 v) { return format("(%.4f, %.4f, %.4f)", tidy(v.x), tidy(v.y), tidy(v.z)); }

// One line of the equation: `sign` (+, =, or a space), the term's name, R G B.
std::string row(const char* sign, const std::string& name, glm::vec3 v) {
    return format("%s %-30s %10.6f %10.6f %10.6f\n", sign, name.c_str(), double(v.r), double(v.g), double(v.b));
}

// The equation of the shading mode, as docs/scene_format.md writes its iterations.
std::string equation(const std::string& mode) {
    if (mode == "emissive") return "I = ke";
    if (mode == "ambient") return "I = ke + ka La";
    if (mode == "diffuse") return "I = ke + ka La + sum_i kd Ld max(0, L.N)";
    return "I = ke + ka La + sum_i (kd Ld max(0, L.N) + " + std::string(mode == "phong" ? "ks Ld max(0, R.V)^n)"
                                                                                         : "ks Ld max(0, N.H)^n)");
}

std::string specularName(const std::string& mode) {
    return mode == "phong" ? "ks Ld max(0, R.V)^n" : "ks Ld max(0, N.H)^n";
}

std::string lightLines(const ProbeReport& r, std::size_t i) {
    const ProbeLight& light = r.lights[i];
    std::string text = format("  light %zu: %s, L = %s, L.N = %.4f%s\n", i, light.type.c_str(), point(light.L).c_str(),
                              double(light.LdotN), light.type == "directional" ? "" : " (Ld after attenuation and spot)");
    text += row("+", "  kd Ld max(0, L.N)", r.terms->diffuse[i]);
    if (r.mode == "phong" || r.mode == "blinn") text += row("+", "  " + specularName(r.mode), r.terms->specular[i]);
    return text;
}

std::string termLines(const ProbeReport& r) {
    const ProbeTerms& t = *r.terms;
    if (t.unlit) return row("=", "I (lines and points: sum only)", t.sum);
    std::string text = equation(r.mode) + "\n";
    if (r.term != "all") text += "(--term " + r.term + ": only that term is drawn, the others are 0)\n";
    text += format("  %-30s %10s %10s %10s\n", "", "R", "G", "B");
    text += row(" ", "ke", t.ke);
    if (r.mode != "emissive") text += row("+", "ka La", t.ambient);
    if (r.mode != "emissive" && r.mode != "ambient")
        for (std::size_t i = 0; i < r.lights.size(); ++i) text += lightLines(r, i);
    text += row("=", "I", t.sum);
    return text;
}

std::string byteLines(const ProbeReport& r) {
    std::string text;
    if (r.terms) {
        const glm::vec3 clamped = glm::clamp(r.terms->sum, 0.0f, 1.0f);
        std::string clipped;
        for (int c = 0; c < 3; ++c)
            if (r.clamped[c]) clipped += std::string(clipped.empty() ? " (clipped: " : ", ") + "RGB"[c];
        std::string line = row(" ", "clamped to [0, 1]", clamped);
        if (!clipped.empty()) line.insert(line.size() - 1, clipped + ")");
        text += line;
    }
    text += format("  %-30s %10u %10u %10u   alpha %u\n", "8-bit, as written (rgba8)", unsigned(r.rgba8[0]),
                   unsigned(r.rgba8[1]), unsigned(r.rgba8[2]), unsigned(r.rgba8[3]));
    return text;
}

}  // namespace

std::string probeText(const ProbeReport& r) {
    std::string text = format("pixel %u,%u of the %ux%u image\n", r.x, r.y, r.width, r.height);
    if (!r.draw) {
        text += "background: no draw covers this pixel\n";
    } else {
        const ProbeDraw& d = *r.draw;
        text += format("draw %u: node %s, geometry %u, mesh %s, material %s\n", d.index, d.names.node.c_str(),
                       d.names.geometry, d.names.mesh.c_str(), d.names.material.c_str());
        text += "P = " + point(r.position) + format("   world space, eye depth %.4f\n", double(r.depth));
        if (r.lit()) text += "N = " + point(r.normal) + "   world space, as lit\n";
        const std::size_t lights = r.terms->diffuse.size();
        text += format("shading %s, interpolation %s, %zu light%s, colour %s, samples %u\n\n", r.mode.c_str(),
                       r.interpolation.c_str(), lights, lights == 1 ? "" : "s", r.color.c_str(), r.samples);
        text += termLines(r);
    }
    text += byteLines(r);
    for (const std::string& note : r.notes) text += "note: " + note + "\n";
    return text;
}

}  // namespace vkphong::capture
