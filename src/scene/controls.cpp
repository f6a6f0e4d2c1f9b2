#include "controls.h"

#include <algorithm>
#include <cmath>

namespace vkphong::scene {
namespace {

float clamped(const Parameter& p, float value) {
    if (p.min) value = std::max(value, *p.min);
    if (p.max) value = std::min(value, *p.max);
    return value;
}

}  // namespace

Controls::Controls(const Scene& scene, std::uint32_t shadingModes, std::uint32_t initialShading)
    : shadingModes_(std::max(shadingModes, 1u)), shading_(std::min(initialShading, shadingModes_ - 1)) {
    adoptScene(scene);
}

void Controls::setParameter(std::size_t index, float value) {
    if (index >= values_.size() || !std::isfinite(value)) return;
    values_[index] = clamped(parameters_[index], value);
}

void Controls::selectParameter(std::size_t index) {
    if (index < parameters_.size()) selected_ = index;
}

float Controls::step(std::size_t index) const {
    if (index >= parameters_.size()) return 0.0f;
    const Parameter& p = parameters_[index];
    if (p.min && p.max) return (*p.max - *p.min) / 100.0f;
    return std::abs(p.value) >= 10.0f ? 1.0f : 0.1f;
}

void Controls::setShading(std::uint32_t mode) {
    if (mode < shadingModes_) shading_ = mode;
}

KeyAction Controls::handleKey(Key key) {
    switch (key) {
        case Key::Digit0: setShading(0); break;
        case Key::Digit1: setShading(1); break;
        case Key::Digit2: setShading(2); break;
        case Key::Digit3: setShading(3); break;
        case Key::Tab:
        case Key::RightBracket: selectNext(+1); break;
        case Key::ShiftTab:
        case Key::LeftBracket: selectNext(-1); break;
        case Key::Right: nudge(+1.0f); break;
        case Key::Left: nudge(-1.0f); break;
        case Key::Up: nudge(+10.0f); break;
        case Key::Down: nudge(-10.0f); break;
        case Key::F1: panelVisible_ = !panelVisible_; break;
        case Key::R: return KeyAction::ResetCamera;
        case Key::F5: return KeyAction::ReloadShaders;
        case Key::F12: return KeyAction::Screenshot;
    }
    return KeyAction::None;
}

void Controls::adoptScene(const Scene& scene) {
    std::vector<float> values;
    std::size_t selected = 0;
    for (std::size_t i = 0; i < scene.parameters.size(); ++i) {
        const Parameter& p = scene.parameters[i];
        const auto old = std::find_if(parameters_.begin(), parameters_.end(),
                                      [&](const Parameter& q) { return q.name == p.name; });
        const bool kept = old != parameters_.end();
        const auto oldIndex = static_cast<std::size_t>(old - parameters_.begin());
        values.push_back(clamped(p, kept ? values_[oldIndex] : p.value));
        if (kept && oldIndex == selected_) selected = i;
    }
    parameters_ = scene.parameters;
    values_ = std::move(values);
    selected_ = selected;
}

void Controls::selectNext(std::ptrdiff_t delta) {
    if (parameters_.empty()) return;
    const auto n = static_cast<std::ptrdiff_t>(parameters_.size());
    const auto current = static_cast<std::ptrdiff_t>(selected_);
    selected_ = static_cast<std::size_t>(((current + delta) % n + n) % n);
}

void Controls::nudge(float steps) {
    if (parameters_.empty()) return;
    setParameter(selected_, values_[selected_] + steps * step(selected_));
}

}  // namespace vkphong::scene
