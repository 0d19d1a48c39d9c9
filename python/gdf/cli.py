"""gdf.cli: the one option parser of the project's commands (siloMesh,
siloCase, siloFit): -name value options with a type and a default, -name
flags, -help."""
import sys


class UsageError(ValueError):
    pass


def parse(argv, opts, flags=(), usage="", positional=False):
    """argv -> (values, positionals).  opts: {name: (type, default)};
    flags: names of value-less switches (False unless given).  -help prints
    usage and exits 0; errors raise UsageError."""
    p = {k: v[1] for k, v in opts.items()}
    p.update({f: False for f in flags})
    rest = []
    i = 0
    while i < len(argv):
        a = argv[i]
        if a in ("-help", "--help", "-h"):
            sys.stdout.write(usage)
            sys.exit(0)
        if not a.startswith("-"):
            if not positional:
                raise UsageError("unexpected argument '%s' (see -help)" % a)
            rest.append(a)
            i += 1
            continue
        key = a.lstrip("-")
        if key in flags:
            p[key] = True
            i += 1
            continue
        if key not in opts:
            raise UsageError("unknown option '%s' (see -help)" % a)
        if i + 1 >= len(argv):
            raise UsageError("option '%s' needs a value" % a)
        try:
            p[key] = opts[key][0](argv[i + 1])
        except ValueError:
            raise UsageError("option '%s': '%s' is not a number"
                             % (a, argv[i + 1]))
        i += 2
    return p, rest
