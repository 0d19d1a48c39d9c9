"""gdf.testing: the PASS/FAIL protocol of the project's tests.  One line
'PASS <what>' or 'FAIL <what>: <detail>' per assertion; bin/test counts
them.

    from gdf.testing import Checks
    c = Checks()
    c.check(abs(x - 1) < 1e-6, "x is one", "x = %g" % x)
    c.close(q, 0.104, 0.01, "Q against the hand value")
    sys.exit(c.status())

A test that runs OpenFOAM calls foam_environment(__file__) first: without
the environment it runs itself again under the project's etc/bashrc.
"""
import os
import sys


def foam_environment(script, top):
    """Re-execute script (with its arguments) under top/etc/bashrc unless
    the OpenFOAM environment is already there."""
    if "FOAM_ETC" not in os.environ:
        os.execvp("bash", ["bash", "-c", '. "%s/etc/bashrc" && exec "%s" "$@"'
                           % (top, os.path.abspath(script)), "run"]
                  + sys.argv[1:])


class Checks:
    def __init__(self, prefix=""):
        self.prefix = prefix + " " if prefix else ""
        self.npass = 0
        self.nfail = 0

    def check(self, ok, what, detail=""):
        ok = bool(ok)
        if ok:
            self.npass += 1
            print("PASS %s%s%s" % (self.prefix, what,
                                   " (%s)" % detail if detail else ""))
        else:
            self.nfail += 1
            print("FAIL %s%s%s" % (self.prefix, what,
                                   ": %s" % detail if detail else ""))
        sys.stdout.flush()
        return ok

    def close(self, value, expected, rtol, what):
        """value within the relative tolerance rtol of expected."""
        try:
            rel = abs(value - expected) / abs(expected) if expected \
                else abs(value)
        except TypeError:
            return self.check(False, what, "value %r" % (value,))
        return self.check(rel <= rtol, what, "%.10g against %.10g, "
                          "rel. diff %.2e, tol %.0e"
                          % (value, expected, rel, rtol))

    def status(self):
        return 0 if self.nfail == 0 else 1
