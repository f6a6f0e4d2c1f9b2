// The module's exception classes and the translation of the capture library's errors
// into them: a broken input raises SceneError or ShaderError, a device problem
// DeviceError, each with the message the command line prints after "vkphong: error: ";
// bad usage raises ValueError.
#include "bindings.h"

#include "capture/batch/batch_error.h"
#include "capture/errors.h"

namespace vkphong::python {
namespace {

PyObject* newError(py::module_& m, const char* name, PyObject* base, const char* doc) {
    PyObject* type = PyErr_NewExceptionWithDoc((std::string("vkphong.") + name).c_str(), doc, base, nullptr);
    if (!type) throw py::error_already_set();
    m.add_object(name, py::handle(type));
    return type;
}

PyObject* errorType = nullptr;
PyObject* sceneErrorType = nullptr;
PyObject* shaderErrorType = nullptr;
PyObject* deviceErrorType = nullptr;
PyObject* validationErrorType = nullptr;

void translate(std::exception_ptr error) {
    try {
        if (error) std::rethrow_exception(error);
    } catch (const py::builtin_exception&) {
        throw;  // pybind11's own
    } catch (const py::error_already_set&) {
        throw;
    } catch (const capture::ValidationFailed& e) {
        PyErr_SetString(validationErrorType, e.what());
    } catch (const batch::BatchError& e) {  // a sweep, frames or shard the batch library refused
        PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const std::invalid_argument&) {
        PyErr_SetString(PyExc_ValueError, capture::currentErrorReport().message.c_str());
    } catch (const std::logic_error& e) {  // a call out of order: probe before render, render during frames
        PyErr_SetString(PyExc_RuntimeError, e.what());
    } catch (const std::exception&) {
        const capture::ErrorReport report = capture::currentErrorReport();
        PyObject* type = deviceErrorType;
        switch (report.kind) {
        case capture::ErrorKind::Scene: type = sceneErrorType; break;
        case capture::ErrorKind::Shader: type = shaderErrorType; break;
        case capture::ErrorKind::Usage: type = PyExc_ValueError; break;
        case capture::ErrorKind::Device:
        case capture::ErrorKind::Other: type = deviceErrorType; break;
        }
        PyErr_SetString(type, report.message.c_str());
    }
}

}  // namespace

void bindErrors(py::module_& m) {
    errorType = newError(m, "Error", PyExc_Exception, "The base of vkphong's own errors.");
    sceneErrorType = newError(m, "SceneError", errorType,
                              "A scene or model file (or a file it reads) that is missing or broken; the message "
                              "names the file and where in it, as `vkphong capture` prints it.");
    shaderErrorType = newError(m, "ShaderError", errorType,
                               "A shader (vert=, frag=) that does not compile: the compiler's messages, FILE:LINE.");
    deviceErrorType = newError(m, "DeviceError", errorType,
                               "No Vulkan device, no device of the name asked for (device=), or a device lost.");
    validationErrorType = newError(m, "ValidationError", errorType,
                                   "The validation layer (validate=True or VKPHONG_VALIDATION=1) reported messages "
                                   "while a frame rendered; they are on stderr.");
    py::register_exception_translator(translate);
}

}  // namespace vkphong::python
