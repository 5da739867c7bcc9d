/* FF_API: how the project's C libraries export a function.  A library that a Python binding loads with
 * ctypes is compiled with FF_LIBRARY defined (clib/libraries.py) and exports the functions marked FF_API;
 * a native FMU's binary is compiled without it, keeps them internal and exports the fmi2 functions alone. */
#ifndef FF_EXPORT_H
#define FF_EXPORT_H

#if !defined(FF_LIBRARY)
#define FF_API
#elif defined(_WIN32)
#define FF_API __declspec(dllexport)
#else
#define FF_API __attribute__((visibility("default")))
#endif

#endif
