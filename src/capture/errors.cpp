#include "capture/errors.h"

#include "gpu/check.h"
#include "gpu/device.h"
#include "glsl/glsl_compiler.h"
#include "io/input_file.h"
#include "io/output_file.h"
#include "image/png_read.h"
#include "scenefile/loader.h"

#include <cstdio>

namespace vkphong::capture {
namespace {

int report(const std::exception& e, int status) {
    std::fprintf(stderr, "vkphong: error: %s\n", e.what());
    return status;
}

}  // namespace

bool validationFailed(const gpu::Instance& instance) {
    if (instance.validationMessages() == 0) return false;
    std::fprintf(stderr, "vkphong: error: %d validation messages\n", instance.validationMessages());
    return true;
}

int runReportingErrors(const std::function<int()>& body) {
    try {
        return body();
    } catch (const scene::SceneError& e) {
        return report(e, kExitBadInput);
    } catch (const glsl::ShaderError& e) {
        return report(e, kExitBadInput);
    } catch (const io::InputFileError& e) {  // not a regular file, too large, missing; a bad limit
        return report(e, kExitBadInput);
    } catch (const image::PngReadError& e) {  // not a PNG, or a broken one
        return report(e, kExitBadInput);
    } catch (const UsageError& e) {
        return report(e, kExitBadInput);
    } catch (const io::OutputUsageError& e) {
        return report(e, kExitBadInput);
    } catch (const gpu::DeviceNotFoundError& e) {
        return report(e, kExitBadInput);
    } catch (const std::invalid_argument& e) {  // input the renderer cannot take
        return report(e, kExitBadInput);
    } catch (const std::exception& e) {  // no device, device lost, unwritable file, ...
        return report(e, kExitFailure);
    }
}

}  // namespace vkphong::capture
