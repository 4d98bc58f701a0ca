// libFuzzer: the RP2040 UF2 checker (cmake/uf2_check.py, the check the build and the flashing
// instructions rely on) run in an embedded Python on the input's bytes. The checker must answer
// every file with its own refusal (uf2_check.Bad, naming the block) or a pass; any other Python
// exception (an IndexError, a struct.error, ...) is a finding, printed with its traceback.
// libFuzzer sees no coverage inside the interpreter (libpython is not instrumented), so a trace
// function feeds the Python lines executed, as transitions from the previous line, into
// libFuzzer's extra counters: guidance through the checker's own branches.
#include <Python.h>
#include <frameobject.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>

// Python keeps its interned objects for the life of the process: LeakSanitizer would report them.
extern "C" const char* __asan_default_options() { return "detect_leaks=0"; }

namespace {

constexpr std::size_t kCounters = 1 << 14;
__attribute__((section("__libfuzzer_extra_counters"))) std::uint8_t counters[kCounters];
std::uintptr_t previous = 0;
PyObject* check = nullptr;
PyObject* bad = nullptr;
PyObject* crc_code = nullptr;  // crc32_mpeg2's code: its bit loop traced line by line is all cost, no branch of the checker's

int trace(PyObject*, PyFrameObject* frame, int what, PyObject*) {
  PyCodeObject* code = PyFrame_GetCode(frame);
  if (what == PyTrace_CALL && reinterpret_cast<PyObject*>(code) == crc_code)
    PyObject_SetAttrString(reinterpret_cast<PyObject*>(frame), "f_trace_lines", Py_False);
  if (what == PyTrace_LINE) {
    const std::uintptr_t here = reinterpret_cast<std::uintptr_t>(code) * 31u +
                                static_cast<std::uintptr_t>(PyFrame_GetLineNumber(frame));
    const std::uintptr_t edge = (here ^ (previous >> 1)) * 0x9E3779B97F4A7C15ull;
    ++counters[(edge >> 40) % kCounters];
    previous = here;
  }
  Py_DECREF(code);
  return 0;
}

void fail_with_python_error(const char* what) {
  PyErr_Print();
  std::fprintf(stderr, "fuzz_uf2: %s\n", what);
  std::abort();
}

void start_python() {
  Py_Initialize();
  PyObject* path = PySys_GetObject("path");  // borrowed
  PyObject* dir = PyUnicode_FromString(RADBAKE_UF2_SCRIPTS);
  if (!path || !dir || PyList_Insert(path, 0, dir) != 0) fail_with_python_error("cannot set sys.path");
  Py_DECREF(dir);
  PyObject* checker = PyImport_ImportModule("uf2_check");
  PyObject* boot2 = PyImport_ImportModule("rp2040_boot2");
  if (!checker || !boot2) fail_with_python_error("cannot import uf2_check from " RADBAKE_UF2_SCRIPTS);
  check = PyObject_GetAttrString(checker, "check");
  bad = PyObject_GetAttrString(checker, "Bad");
  PyObject* crc = PyObject_GetAttrString(boot2, "crc32_mpeg2");
  crc_code = crc ? PyObject_GetAttrString(crc, "__code__") : nullptr;
  if (!check || !bad || !crc_code) fail_with_python_error("uf2_check.check, uf2_check.Bad or crc32_mpeg2 missing");
  Py_XDECREF(crc);
  PyEval_SetTrace(trace, nullptr);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (!check) start_python();
  PyObject* bytes = PyBytes_FromStringAndSize(reinterpret_cast<const char*>(data), static_cast<Py_ssize_t>(size));
  if (!bytes) fail_with_python_error("cannot make the input a bytes object");
  previous = 0;
  PyObject* result = PyObject_CallOneArg(check, bytes);
  Py_DECREF(bytes);
  if (result) {
    Py_DECREF(result);
  } else if (PyErr_ExceptionMatches(bad)) {
    PyErr_Clear();
  } else {
    fail_with_python_error("the UF2 checker failed on this input with an exception other than its own Bad");
  }
  return 0;
}
