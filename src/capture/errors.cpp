#include "capture/errors.h"

#include "gpu/check.h"
#include "gpu/device.h"
#include "glsl/glsl_compiler.h"
#include "io/input_file.h"
#include "io/output_file.h"
#include "image/png_read.h"
#include "render/renderer.h"
#include "scenefile/loader.h"

#include <cstdio>

namespace vkphong::capture {
namespace {

int report(const std::string& message, int status) {
    std::fprintf(stderr, "vkphong: error: %s\n", message.c_str());
    return status;
}

int report(const std::exception& e, int status) { return report(std::string(e.what()), status); }

}  // namespace

bool validationFailed(const gpu::Instance& instance) { return validationFailed(instance.validationMessages()); }

bool validationFailed(int validationMessages) {
    if (validationMessages == 0) return false;
    std::fprintf(stderr, "vkphong: error: %d validation messages\n", validationMessages);
    return true;
}

int runReportingErrors(const std::function<int()>& body) {
    try {
        return body();
    } catch (const import::SceneError& e) {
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
    } catch (const gpu::DeviceNotFoundError& e) {  // the request's device field
        return report(FieldText{Field::Device, " \"" + e.filter() + "\": " + e.problem()}.str(), kExitBadInput);
    } catch (const render::SampleCountError& e) {  // and its samples
        const std::string count = std::string(" ").append(std::to_string(e.samples()));
        return report(FieldText{Field::Samples, count + ": " + e.problem()}.str(), kExitBadInput);
    } catch (const std::invalid_argument& e) {  // input the renderer cannot take
        return report(e, kExitBadInput);
    } catch (const std::exception& e) {  // no device, device lost, unwritable file, ...
        return report(e, kExitFailure);
    }
}

}  // namespace vkphong::capture
