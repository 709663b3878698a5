"""What decides the OpenGL tplib gets on this machine, measured, and the advice derived from it.

When no context can be made, or one lacks what the lab uses, the advice names the cause that
was measured, not a guess: an environment variable that changes what Mesa offers
(:data:`OVERRIDES`, set: :func:`overrides`), an X11 backend without a display, a library that
does not load (:func:`missing_libraries`, with its packages), or, with all of them fine, what
the driver itself offers.  Installing packages is advised only for a library that is missing.
:mod:`tplib.doctor` prints the same facts.
"""
from __future__ import annotations

import ctypes
import os
from pathlib import Path

from tplib.gl.messages import N_, _

REQUIRED = "4.3"  # the context tplib asks for (tplib.gl.context.REQUIRED_GL_VERSION)

OVERRIDES = {
    "MESA_GL_VERSION_OVERRIDE": N_("Mesa offers the OpenGL version it names instead of the "
                                   "driver's"),
    "MESA_GLSL_VERSION_OVERRIDE": N_("Mesa compiles only the GLSL versions up to the one it "
                                     "names (tplib's shaders are GLSL 4.30), and offers no "
                                     "OpenGL above it"),
    "MESA_EXTENSION_OVERRIDE": N_("Mesa turns the extensions it names on or off (without "
                                  "GL_ARB_compute_shader: no compute shaders, and no OpenGL "
                                  "4.3)"),
    "GALLIUM_DRIVER": N_("Mesa renders with the driver it names (softpipe offers OpenGL 3.3 "
                         "only; llvmpipe, the default without a GPU, offers 4.5)"),
    "LIBGL_ALWAYS_SOFTWARE": N_("Mesa renders in software, on the CPU, even where there is a "
                                "GPU"),
    "MESA_LOADER_DRIVER_OVERRIDE": N_("Mesa loads the hardware driver it names instead of the "
                                      "GPU's own"),
    "LIBGL_DRIVERS_PATH": N_("Mesa looks for its drivers only in the folders it names"),
    "__EGL_VENDOR_LIBRARY_FILENAMES": N_("libEGL loads only the EGL drivers it names"),
    "__EGL_VENDOR_LIBRARY_DIRS": N_("libEGL looks for EGL drivers only in the folders it names"),
    "EGL_PLATFORM": N_("EGL uses the window system it names"),
    "GLCONTEXT_LINUX_LIBGL": N_("moderngl loads the libGL it names"),
    "GLCONTEXT_LINUX_LIBEGL": N_("moderngl loads the libEGL it names"),
}
"""The environment variables that change which OpenGL tplib gets, and what each does."""

# the libraries an EGL context of Mesa needs, and the packages that hold them
LIBRARIES = {
    "libEGL.so.1": ("libegl1", "libglvnd-egl"),
    "libGL.so.1": ("libgl1", "libglvnd-glx"),
    "libEGL_mesa.so.0": ("libegl-mesa0", "mesa-libEGL"),
    "libgbm.so.1": ("libgbm1", "mesa-libgbm"),
}
DRI_DRIVER = ("swrast_dri.so", ("libgl1-mesa-dri", "mesa-dri-drivers"))
"""Mesa's software driver (llvmpipe), in the ``dri`` folder beside libEGL_mesa."""


def overrides() -> list[tuple[str, str, str]]:
    """``(name, value, what it does)`` of each :data:`OVERRIDES` variable set here."""
    return [(name, os.environ[name], _(effect)) for name, effect in OVERRIDES.items()
            if name in os.environ]


def _loaded_path(soname: str) -> Path | None:
    """Where the loaded library ``soname`` lives (Linux: read from ``/proc/self/maps``)."""
    try:
        maps = Path("/proc/self/maps").read_text()
    except OSError:  # not Linux
        return None
    for line in maps.splitlines():
        fields = line.split()
        if len(fields) >= 6 and Path(fields[-1]).name.startswith(soname):
            return Path(fields[-1])
    return None


def missing_libraries() -> list[tuple[str, tuple[str, str]]]:
    """``(library, (Debian package, Fedora package))`` of each library a Mesa EGL context needs
    that does not load here, Mesa's software driver included when libEGL_mesa loads."""
    missing = []
    for soname, packages in LIBRARIES.items():
        try:
            ctypes.CDLL(soname)
        except OSError:
            missing.append((soname, packages))
    mesa = _loaded_path("libEGL_mesa.so.0")
    if mesa is not None and "LIBGL_DRIVERS_PATH" not in os.environ:
        name, packages = DRI_DRIVER
        if not (mesa.parent / "dri" / name).exists():
            missing.append((name, packages))
    return missing


INSTALL_HINT = N_("""\
tplib renders offscreen with OpenGL >= 4.3 through EGL.  No such context could be made.
Install an EGL loader and Mesa's EGL driver:
  Debian/Ubuntu:  sudo apt-get install {debian}
  Fedora:         sudo dnf install {fedora}
  conda:          conda install -c conda-forge libegl libgl   (the glvnd loaders; the Mesa
                  driver they load, libEGL_mesa, still comes from the system packages above)
Without a GPU, Mesa's llvmpipe (software OpenGL 4.5) is used; with one, its vendor driver.
Then check with:  python -m tplib doctor""")
ALL_PACKAGES = ("libegl1 libegl-mesa0 libgl1 libgl1-mesa-dri libgbm1",
                "mesa-libEGL mesa-dri-drivers")


def install_hint(missing=None) -> str:
    """The install hint for the ``missing`` libraries' packages (default: every package)."""
    if missing:
        debian = " ".join(dict.fromkeys(p[0] for _n, p in missing))
        fedora = " ".join(dict.fromkeys(p[1] for _n, p in missing))
    else:
        debian, fedora = ALL_PACKAGES
    return _(INSTALL_HINT).format(debian=debian, fedora=fedora)


def failure_advice(backend: str, offered: str | None = None, lacking: str | None = None) -> str:
    """What to do when no context tplib can use could be made, derived from what was measured.

    Parameters
    ----------
    backend : str
        The backend asked for (``egl`` or ``x11``).
    offered : str, optional
        What the driver offers when asked for any context (``"4.2 (Core Profile) Mesa 22.3.6,
        llvmpipe"``), when that was measured; None when not even that could be made.
    lacking : str, optional
        What the context that was made lacks (a feature, an entry point), when it was made.
    """
    found = overrides()
    check = _("Then check with:  python -m tplib doctor")
    if found:
        names = "\n".join(f"  {name}={value}: {effect}" for name, value, effect in found)
        unset = " ".join(name for name, _v, _e in found)
        what = (_("the driver offers OpenGL {offered} with them").format(offered=offered)
                if offered else _("no context at all could be made with them"))
        return _("This environment sets variables that change the OpenGL Mesa offers, and "
                 "tplib needs a {required} core context ({what}):\n{names}\nUnset them "
                 "(unset {unset}, or remove them from the kernel's environment) and restart "
                 "the kernel.\n{check}").format(required=REQUIRED, what=what, names=names,
                                                unset=unset, check=check)
    if backend == "x11":
        display = os.environ.get("DISPLAY")
        where = (_("DISPLAY={display} could not be used").format(display=display) if display
                 else _("DISPLAY is not set (no X server)"))
        return _("TPLIB_GL_BACKEND=x11 asks for GLX, which needs an X display, and {where}. "
                 "Unset TPLIB_GL_BACKEND to render offscreen through EGL, which needs no "
                 "display (the default), or start tplib where an X server runs.\n"
                 "{check}").format(where=where, check=check)
    missing = missing_libraries()
    if missing:
        return (_("These libraries do not load: {names}.").format(
            names=", ".join(n for n, _p in missing)) + "\n" + install_hint(missing))
    if offered and lacking:
        return _("The libraries OpenGL needs load ({names}) and no variable changes Mesa, but "
                 "the driver's OpenGL ({offered}) lacks {lacking}: on a machine with a GPU, "
                 "update its driver (or use Mesa's llvmpipe, software OpenGL 4.5, Mesa 20 or "
                 "later); installing the packages again changes nothing.\n{check}").format(
            names=", ".join(LIBRARIES), offered=offered, lacking=lacking, check=check)
    if offered:
        return _("The libraries OpenGL needs load ({names}) and no variable changes Mesa, but "
                 "the driver offers OpenGL {offered}, and tplib needs {required}: on a machine "
                 "with a GPU, update its driver (or use Mesa's llvmpipe, software OpenGL 4.5, "
                 "Mesa 20 or later); installing the packages again changes nothing.\n"
                 "{check}").format(names=", ".join(LIBRARIES), offered=offered,
                                   required=REQUIRED, check=check)
    return _("The libraries OpenGL needs load ({names}) and no variable changes Mesa, yet no "
             "OpenGL context at all could be made: the driver failed (its error is above); "
             "installing the packages again changes nothing. On a machine with a GPU, check "
             "its driver; without one, Mesa's llvmpipe (software OpenGL 4.5) needs Mesa 20 or "
             "later.\n{check}").format(names=", ".join(LIBRARIES), check=check)


def compute_advice() -> str:
    """Why a context has no compute shaders, and what the marching cubes do instead."""
    found = [(n, v) for n, v, _e in overrides()
             if n in ("MESA_EXTENSION_OVERRIDE", "MESA_GL_VERSION_OVERRIDE",
                      "MESA_GLSL_VERSION_OVERRIDE", "GALLIUM_DRIVER")]
    cause = (_("set here: {names}; unset them and restart the kernel to get them back").format(
        names=", ".join(f"{n}={v}" for n, v in found)) if found
        else _("the driver does not offer them"))
    return _("this OpenGL has no compute shaders ({cause}): the marching cubes take the "
             "transform-feedback path (the lab's passes) everywhere, the same triangles, "
             "slower above 16³ cells").format(cause=cause)
