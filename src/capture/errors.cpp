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

bool validationFailed(const gpu::Instance& instance) { return validationFailed(instance.validationMessages()); }

bool validationFailed(int validationMessages) {
    if (validationMessages == 0) return false;
    std::fprintf(stderr, "vkphong: error: %d validation messages\n", validationMessages);
    return true;
}

ErrorReport currentErrorReport() {
    try {
        throw;
    } catch (const import::SceneError& e) {
        return {ErrorKind::Scene, e.what(), kExitBadInput};
    } catch (const glsl::ShaderError& e) {
        return {ErrorKind::Shader, e.what(), kExitBadInput};
    } catch (const io::InputFileError& e) {  // not a regular file, too large, missing; a bad limit
        return {ErrorKind::Scene, e.what(), kExitBadInput};
    } catch (const image::PngReadError& e) {  // not a PNG, or a broken one
        return {ErrorKind::Scene, e.what(), kExitBadInput};
    } catch (const UsageError& e) {
        return {ErrorKind::Usage, e.what(), kExitBadInput};
    } catch (const io::OutputUsageError& e) {
        return {ErrorKind::Usage, e.what(), kExitBadInput};
    } catch (const gpu::DeviceNotFoundError& e) {  // the request's device field
        return {ErrorKind::Device, FieldText{Field::Device, " \"" + e.filter() + "\": " + e.problem()}.str(),
                kExitBadInput};
    } catch (const render::SampleCountError& e) {  // and its samples
        const std::string count = std::string(" ").append(std::to_string(e.samples()));
        return {ErrorKind::Usage, FieldText{Field::Samples, count + ": " + e.problem()}.str(), kExitBadInput};
    } catch (const std::invalid_argument& e) {  // input the renderer cannot take
        return {ErrorKind::Usage, e.what(), kExitBadInput};
    } catch (const std::exception& e) {  // no device, device lost, unwritable file, ...
        return {ErrorKind::Device, e.what(), kExitFailure};
    }
}

int runReportingErrors(const std::function<int()>& body) {
    try {
        return body();
    } catch (const std::exception&) {
        const ErrorReport report = currentErrorReport();
        std::fprintf(stderr, "vkphong: error: %s\n", report.message.c_str());
        return report.status;
    }
}

}  // namespace vkphong::capture
