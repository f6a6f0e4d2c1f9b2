#include "obj/obj_triangulate.h"

#include <cmath>
#include <utility>

namespace vkphong::import {
namespace {

double cross2(const glm::dvec2& a, const glm::dvec2& b) { return a.x * b.y - a.y * b.x; }

// Inside or on the edges of the counter-clockwise triangle abc: a corner on a diagonal
// blocks the ear as much as one inside it.
bool inTriangle(const glm::dvec2& p, const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
    return cross2(b - a, p - a) >= 0.0 && cross2(c - b, p - b) >= 0.0 && cross2(a - c, p - c) >= 0.0;
}

// u and v with u x v = n: the plane's axes, so counter-clockwise about n stays
// counter-clockwise in (u, v).
std::pair<glm::dvec3, glm::dvec3> planeAxes(const glm::dvec3& normal) {
    const glm::dvec3 n = glm::normalize(normal);
    const glm::dvec3 a = std::abs(n.x) < 0.6 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    const glm::dvec3 u = glm::normalize(glm::cross(a, n));
    return {u, glm::cross(n, u)};
}

}  // namespace

glm::dvec3 newellNormal(std::span<const glm::dvec3> corners) {
    // Sum of the cross products of the fan from the first corner: the same as Newell's
    // formula, with smaller numbers (differences from one corner) for far-off polygons.
    glm::dvec3 n(0.0);
    for (std::size_t i = 1; i + 1 < corners.size(); ++i) {
        n += glm::cross(corners[i] - corners[0], corners[i + 1] - corners[0]);
    }
    return n;
}

const std::vector<CornerTriangle>& EarClipper::triangulate(std::span<const glm::dvec3> corners,
                                                           const glm::dvec3& normal) {
    const auto [u, v] = planeAxes(normal);
    points_.clear();
    left_.clear();
    triangles_.clear();
    for (std::size_t i = 0; i < corners.size(); ++i) {
        const glm::dvec3 d = corners[i] - corners[0];
        points_.emplace_back(glm::dot(d, u), glm::dot(d, v));
        left_.push_back(static_cast<std::uint32_t>(i));
    }
    std::size_t start = 0;  // after the last cut, where the next ear most likely is
    // Once no corner is an ear the polygon's edges cross: ear tests (each a pass over the
    // corners) are skipped from then on, so such a face costs n^2, not n^3.
    bool simple = true;
    while (left_.size() > 3) {
        std::size_t best = 0;
        bool found = false;
        for (std::size_t k = 0; k < left_.size() && !found; ++k) {
            const std::size_t at = (start + k) % left_.size();
            if (simple && isEar(at)) {
                best = at;
                found = true;
            } else if (turn(at) > turn(best)) {
                best = at;
            }
        }
        simple = simple && found;
        clip(best);  // an ear, or failing one (edges crossing) the most convex corner
        start = best % left_.size();
    }
    triangles_.push_back({left_[0], left_[1], left_[2]});
    return triangles_;
}

double EarClipper::turn(std::size_t at) const {
    const std::size_t m = left_.size();
    const glm::dvec2& a = points_[left_[(at + m - 1) % m]];
    const glm::dvec2& b = points_[left_[at]];
    const glm::dvec2& c = points_[left_[(at + 1) % m]];
    return cross2(b - a, c - b);
}

bool EarClipper::isEar(std::size_t at) const {
    if (!(turn(at) > 0.0)) return false;  // reflex or straight: its triangle is outside or flat
    const std::size_t m = left_.size();
    const glm::dvec2& a = points_[left_[(at + m - 1) % m]];
    const glm::dvec2& b = points_[left_[at]];
    const glm::dvec2& c = points_[left_[(at + 1) % m]];
    for (std::size_t k = 2; k + 1 < m; ++k) {  // the other corners
        const glm::dvec2& p = points_[left_[(at + k) % m]];
        if (p == a || p == b || p == c) continue;  // a corner touching itself, not inside
        if (inTriangle(p, a, b, c)) return false;
    }
    return true;
}

void EarClipper::clip(std::size_t at) {
    const std::size_t m = left_.size();
    triangles_.push_back({left_[(at + m - 1) % m], left_[at], left_[(at + 1) % m]});
    left_.erase(left_.begin() + static_cast<std::ptrdiff_t>(at));
}

}  // namespace vkphong::import
