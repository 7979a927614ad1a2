"""Command lines of the tutorials' and tests' scripts, in OpenFOAM's style:
single-dash options (-case, -plot), -help, no abbreviations.

    p = argumentParser(__doc__)     the description from the docstring
    addCase(p)                      -case <dir> (default: the current folder)
    args = p.parse_args()
    fail("message")                 'script: message' on stderr, exit 1
"""
import argparse
import os
import sys


def argumentParser(doc=None, **kw):
    p = argparse.ArgumentParser(
        prog=os.path.basename(sys.argv[0]), description=doc,
        formatter_class=argparse.RawDescriptionHelpFormatter,
        allow_abbrev=False, add_help=False, **kw)
    p.add_argument("-help", "--help", action="help",
                   help="print this usage and exit")
    return p


def addCase(p, positional=False):
    """The case folder: -case <dir>, or a positional [case]"""
    if positional:
        p.add_argument("case", nargs="?", default=".",
                       help="the case folder (default: the current one)")
    else:
        p.add_argument("-case", default=".", metavar="dir",
                       help="the case folder (default: the current one)")
    return p


def fail(message, status=1):
    sys.stderr.write("%s: %s\n" % (os.path.basename(sys.argv[0]), message))
    sys.exit(status)
