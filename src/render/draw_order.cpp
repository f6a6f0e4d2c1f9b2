#include "draw_order.h"

#include <algorithm>
#include <numeric>

namespace vkphong::render {

std::vector<std::size_t> listOrder(std::size_t count) {
    std::vector<std::size_t> order(count);
    std::iota(order.begin(), order.end(), std::size_t{0});
    return order;
}

std::vector<std::size_t> drawOrder(const scene::DrawList& draws, const std::function<bool(const scene::Draw&)>& blended,
                                   const std::function<glm::vec3(const scene::Draw&)>& centre, const glm::mat4& view) {
    std::vector<std::size_t> order = listOrder(draws.size());
    const auto firstBlended =
        std::stable_partition(order.begin(), order.end(), [&](std::size_t i) { return !blended(draws[i]); });
    if (firstBlended == order.end()) return order;
    // The eye looks along -z in view space: the most negative z is the farthest.
    std::vector<float> depth(draws.size());
    for (auto it = firstBlended; it != order.end(); ++it)
        depth[*it] = (view * draws[*it].model * glm::vec4(centre(draws[*it]), 1.0f)).z;
    std::stable_sort(firstBlended, order.end(), [&](std::size_t a, std::size_t b) { return depth[a] < depth[b]; });
    return order;
}

}  // namespace vkphong::render
