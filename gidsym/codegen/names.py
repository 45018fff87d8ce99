"""C identifier rules of the generated code: the C keywords, the C library's identifiers, the
folder's file and header names, the reserved prefixes and the longest name, and the checks that
refuse a name the C code could not carry. Names only: no C text is written here.

:data:`C_KEYWORDS` is the one list of C keywords of gidsym (:mod:`gidsym.model.chain` refuses
them as segment and load names too).
"""

from __future__ import annotations

import re

#: The keywords of C99: never an identifier of the emitted code.
C_KEYWORDS = frozenset(
    "auto break case char const continue default do double else enum extern float for goto if "
    "inline int long register restrict return short signed sizeof static struct switch typedef "
    "union unsigned void volatile while _Bool _Complex _Imaginary".split()
)
#: Refused even where a name is not a symbol (a slot): the keywords and ``main``.
NOT_IDENTIFIERS = C_KEYWORDS | {"main"}
_IDENT = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*$")

#: Identifiers of the C library the emitted code includes (C99 math.h, stdio.h, stdlib.h,
#: string.h; POSIX pthread.h with the sched.h and time.h it brings: glibc's declarations under
#: ``-std=c99``, listed with ``gcc -aux-info``, plus their macros, types and objects). A function
#: or library of that name would redefine them ("conflicting types for 'sqrt'").
C_LIBRARY = frozenset("""
    BUFSIZ CLOCKS_PER_SEC CLOCK_MONOTONIC CLOCK_REALTIME EOF EXIT_FAILURE EXIT_SUCCESS FILE
    FILENAME_MAX FOPEN_MAX FP_ILOGB0 FP_ILOGBNAN FP_INFINITE FP_NAN FP_NORMAL FP_SUBNORMAL FP_ZERO
    HUGE_VAL HUGE_VALF HUGE_VALL INFINITY L_tmpnam MATH_ERREXCEPT MATH_ERRNO MB_CUR_MAX NAN NULL
    RAND_MAX SEEK_CUR SEEK_END SEEK_SET TMP_MAX abort abs acos acosf acosh acoshf acoshl acosl
    asctime asctime_r asin asinf asinh asinhf asinhl asinl assert atan atan2 atan2f atan2l atanf
    atanh atanhf atanhl atanl atexit atof atoi atol atoll bsearch calloc cbrt cbrtf cbrtl ceil ceilf
    ceill clearerr clock clock_getres clock_gettime clock_settime clock_t clockid_t copysign
    copysignf copysignl cos cosf cosh coshf coshl cosl ctermid ctime ctime_r daylight difftime div
    div_t double_t erf erfc erfcf erfcl erff erfl errno exit exp exp2 exp2f exp2l expf expl expm1
    expm1f expm1l fabs fabsf fabsl fclose fdim fdimf fdiml fdopen feof ferror fflush fgetc fgetpos
    fgets fileno float_t flockfile floor floorf floorl fma fmaf fmal fmax fmaxf fmaxl fmin fminf
    fminl fmod fmodf fmodl fopen fpclassify fpos_t fprintf fputc fputs fread free freopen frexp
    frexpf frexpl fscanf fseek fsetpos ftell ftrylockfile funlockfile fwrite getc getc_unlocked
    getchar getchar_unlocked getenv gets gmtime gmtime_r hypot hypotf hypotl ilogb ilogbf ilogbl
    isfinite isgreater isgreaterequal isinf isless islessequal islessgreater isnan isnormal
    isunordered labs ldexp ldexpf ldexpl ldiv ldiv_t lgamma lgammaf lgammal llabs lldiv lldiv_t
    llrint llrintf llrintl llround llroundf llroundl localtime localtime_r log log10 log10f log10l
    log1p log1pf log1pl log2 log2f log2l logb logbf logbl logf logl lrint lrintf lrintl lround
    lroundf lroundl main malloc math_errhandling mblen mbstowcs mbtowc memchr memcmp memcpy memmove
    memset mktime modf modff modfl nan nanf nanl nanosleep nearbyint nearbyintf nearbyintl nextafter
    nextafterf nextafterl nexttoward nexttowardf nexttowardl offsetof pclose perror pid_t popen pow
    powf powl printf ptrdiff_t putc putc_unlocked putchar putchar_unlocked puts qsort rand rand_r
    realloc remainder remainderf remainderl remove remquo remquof remquol rename rewind rint rintf
    rintl round roundf roundl scalbln scalblnf scalblnl scalbn scalbnf scalbnl scanf
    sched_get_priority_max sched_get_priority_min sched_getparam sched_getscheduler sched_param
    sched_rr_get_interval sched_setparam sched_setscheduler sched_yield setbuf setvbuf sigevent
    signbit signgam sin sinf sinh sinhf sinhl sinl size_t snprintf sprintf sqrt sqrtf sqrtl srand
    sscanf stderr stdin stdout strcat strchr strcmp strcoll strcpy strcspn strerror strftime strlen
    strncat strncmp strncpy strpbrk strrchr strspn strstr strtod strtof strtok strtok_r strtol
    strtold strtoll strtoul strtoull strxfrm system tan tanf tanh tanhf tanhl tanl tgamma tgammaf
    tgammal time time_t timer_create timer_delete timer_getoverrun timer_gettime timer_settime
    timer_t timespec timezone tm tmpfile tmpnam trunc truncf truncl tzname tzset ungetc va_list
    vfprintf vfscanf vprintf vscanf vsnprintf vsprintf vsscanf wchar_t wcstombs wctomb
""".split())
#: The C names of the standalone folder's files that a chain name would take (``NAME.c``,
#: ``NAME.h`` beside ``example.c``; compared ignoring case, for case-insensitive file systems).
C_FILE_NAMES = frozenset({"example"})
#: Headers (the C99 standard's, and the POSIX and compiler headers the compiled library
#: includes): a chain of that name would write a ``NAME.h`` that shadows it where the folder is
#: on the include path (CMake's target_include_directories).
C_HEADERS = frozenset("""
    assert complex ctype errno fenv float inttypes iso646 limits locale math setjmp signal stdarg
    stdbool stddef stdint stdio stdlib string tgmath time wchar wctype
    pthread sched features alloca endian immintrin emmintrin xmmintrin mm_malloc unistd
""".split())
#: Prefixes of identifiers of CasADi's runtime, gidsym's templates (every internal symbol,
#: parameter and local of the emitted code, and macro) and POSIX threads.
C_RESERVED_PREFIXES = ("casadi_", "CASADI_", "gidsym_", "GIDSYM_", "pthread_", "PTHREAD_", "__")

#: The longest chain, segment, load or C name: names end up in file names (``NAME_lanes.c``,
#: ``NAME_NAME_scs.c`` of a split library, cache entries) under the common 255-byte limit of a
#: file name, and in longer C symbols and CasADi slot names (``cop_LOAD``).
MAX_NAME_LENGTH = 64
#: Names derived from those (``NAME_jacobian_kinematics``, slots ``cop_<load>``) may be this much longer.
MAX_SUFFIX_LENGTH = 32


def check_identifier(kind: str, name: str, symbol: bool = True, error: type = ValueError,
                     max_length: int = MAX_NAME_LENGTH) -> str:
    """``name`` if it is a C identifier and, for a ``symbol`` (a function or library prefix),
    none of the C library's identifiers (:data:`C_LIBRARY`), not a reserved prefix, not a file
    or header name of the folder; else ``error`` naming ``kind`` (e.g. the chain file field it
    comes from) and why.

    The emitted code's own names all carry the prefix ``gidsym_`` (``GIDSYM_``), so the only
    names a chain's can meet are the ones it exports: ``NAME`` and ``NAME_<suffix>``. Those are
    checked here against the C99 library the standalone folder includes; the compiled library
    also checks them against the headers its compiler really has
    (:func:`gidsym.compiled.solver.check_header_names`)."""
    if not isinstance(name, str) or not _IDENT.match(name) or name in NOT_IDENTIFIERS:
        raise error(f"{kind} {name!r}: expected a C identifier (letters, digits, _; not a C keyword)")
    if len(name) > max_length:
        raise error(f"{kind} {name[:40]!r}... ({len(name)} characters): too long, at most {max_length} "
                    "characters (it names files and C symbols)")
    if symbol:
        why = None
        if name in C_LIBRARY:
            why = ("is an identifier of the C library the generated code includes "
                   "(math.h, stdio.h, stdlib.h, string.h)")
        elif name.lower() in C_FILE_NAMES:
            why = "would be the name of a file of the generated folder itself (example.c)"
        elif name.lower() in C_HEADERS:
            why = f"would write {name}.h, which shadows the C header <{name.lower()}.h>"
        elif name.startswith(C_RESERVED_PREFIXES):
            why = ("starts with a prefix reserved for CasADi's, gidsym's and POSIX threads' symbols "
                   f"({', '.join(C_RESERVED_PREFIXES)})")
        if why:
            raise error(f"{kind} {name!r} {why}: the C code would not build; choose another name")
    return name


# -- the standalone folder's build files and MEX gateways -------------------------------------------
#: Target names CMake reserves (``cmGlobalGenerator::IsReservedTarget``, policy CMP0037: the
#: generators' own targets, CTest's ``test``/``RUN_TESTS`` and CPack's ``package``/``PACKAGE``/
#: ``package_source`` once enabled, the Makefile and Ninja generators' ``depend``,
#: ``list_install_components``, ``cmake_check_build_system``, ``cmake_force``, the CTest module's
#: dashboard targets), compared ignoring case: Visual Studio and Xcode write a project file per
#: target, ``ZERO_CHECK.vcxproj`` beside ``zero_check.vcxproj`` on a case-insensitive file system.
CMAKE_RESERVED_TARGETS = frozenset(x.lower() for x in """
    all ALL_BUILD help install INSTALL preinstall clean edit_cache rebuild_cache ZERO_CHECK test
    RUN_TESTS package PACKAGE package_source depend list_install_components cmake_check_build_system
    cmake_force Continuous Experimental Nightly NightlyMemoryCheck
""".split())
#: The targets of the folder's own Makefile (``make check`` of a folder without a self-test and
#: a chain ``check`` would build ``check.c`` as a program by make's implicit rule).
MAKE_TARGETS = frozenset({"all", "example", "run", "check", "clean"})

#: Identifiers a MEX gateway's ``#include "mex.h"`` brings (MATLAB's mex.h, matrix.h, tmwtypes.h;
#: GNU Octave's mex.h, mexproto.h, mxarray.h, octave-config.h and the C headers they include:
#: stdbool.h, stdint.h, inttypes.h), beyond :data:`C_LIBRARY`: the MEX API's ``mx*``, ``mex*``,
#: ``mw*`` (``mxArray``, ``mwSize``, ``mwIndex``, ``mexFunction``, ``mexErrMsgIdAndTxt``; and
#: ``mex`` itself, whose ``mex.h`` would shadow the API's header), tmwtypes' ``*_T``
#: (``real_T``, ``int32_T``), the vendors' macro prefixes, and the C99 integer and boolean names.
#: Static (generation cannot read MATLAB's headers); a test checks it against Octave's.
MEX_PATTERN = re.compile(
    r"^(mx|mex|mw)([A-Z0-9_]|$)"
    r"|_T$"
    r"|^(MX|MEX|MW|TMW|LIBMW|MATLAB|OCTAVE|octave|OCTARRAY|OCTINTERP|OCTGUI|OCTGRAPHICS|F77|HAVE_OCTAVE)(_|$)"
    r"|^u?int(8|16|32|64|ptr|max)_t$|^u?int_(fast|least)(8|16|32|64)_t$"
    r"|^U?INT(8|16|32|64|MAX|PTR|_FAST(8|16|32|64)|_LEAST(8|16|32|64))_(MAX|MIN|C)$"
    r"|^(PRI|SCN)[diouxX](8|16|32|64|FAST(8|16|32|64)|LEAST(8|16|32|64)|MAX|PTR)$"
    r"|^(SIZE|PTRDIFF|SIG_ATOMIC|WCHAR|WINT)_(MAX|MIN)$"
)
#: Names of that kind outside :data:`MEX_PATTERN`.
MEX_NAMES = frozenset("""
    bool true false TRUE FALSE Matrix REAL COMPLEX EXTERN_C imaxabs imaxdiv imaxdiv_t strtoimax
    strtoumax wcstoimax wcstoumax
""".split())


def check_folder_name(kind: str, name: str, mex: bool, error: type = ValueError) -> str:
    """``name`` if it can be the C prefix of a standalone folder (already a valid C name:
    :func:`check_identifier`): none of its CMake targets (``NAME``, ``NAME_example``,
    ``NAME_check``) is one CMake reserves (:data:`CMAKE_RESERVED_TARGETS`), it is not a target of
    the folder's Makefile (:data:`MAKE_TARGETS`), and, with the MEX gateways (``mex``), it is not
    an identifier ``mex.h`` brings (:data:`MEX_PATTERN`, :data:`MEX_NAMES`); else ``error``
    naming ``kind`` and why."""
    for target in (name, f"{name}_example", f"{name}_check"):
        if target.lower() in CMAKE_RESERVED_TARGETS:
            raise error(f"{kind} {name!r}: CMakeLists.txt would define the target {target!r}, a name CMake "
                        "reserves (compared ignoring case: all, clean, help, install, test, package, "
                        "edit_cache, rebuild_cache, ZERO_CHECK, ...); choose another name")
    if name in MAKE_TARGETS:
        raise error(f"{kind} {name!r} is a target of the folder's Makefile ({', '.join(sorted(MAKE_TARGETS))}); "
                    "choose another name")
    if mex and (name in MEX_NAMES or MEX_PATTERN.search(name)):
        raise error(f"{kind} {name!r} is an identifier of the MATLAB / Octave MEX API that the gateways include "
                    "(mex.h: mx*, mex*, mw*, *_T types, the C99 integer and boolean names; a file mex.h would "
                    "shadow MATLAB's): the gateway would not build; choose another name")
    return name
