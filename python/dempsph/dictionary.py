"""OpenFOAM dictionaries in Python.

    readDict(fileName)        nested FoamDict of the file's entries
    lookup(d, "a/b/c")        a scoped entry ('/' or '.' separated)
    checkKeywords(d, valid)   unknown keywords stop with the file and the
                              valid ones
    writeDict(path, body)     a dictionary file with the usual header

Values are strings of the entry's tokens ("0.2", "(0 0 1)", "yes");
scalar(), switch() convert them.  #include and #includeIfPresent are
followed (relative to the including file, $FOAM_CASE and environment
variables expanded) and merged as OpenFOAM merges them: a later entry
replaces an earlier one, a later sub-dictionary is merged into it.  Other
directives (#calc, #codeStream, ...) and $variables are kept as text.
"""
import os
import re

HEADER = """\
/*--------------------------------*- C++ -*----------------------------------*\\
| =========                 |                                                 |
| \\\\      /  F ield         | dempsphFoam: DEM-SPH particle solver            |
|  \\\\    /   O peration     | built on OpenFOAM v1912                         |
|   \\\\  /    A nd           |                                                 |
|    \\\\/     M anipulation  |                                                 |
\\*---------------------------------------------------------------------------*/
"""

FOAMFILE = """\
FoamFile
{
    version     2.0;
    format      ascii;
    class       %s;
    location    "%s";
    object      %s;
}
// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

"""

FOOTER = ("\n// ****************************************************"
          "********************* //\n")


class DictionaryError(Exception):
    """A dictionary that cannot be read, or an entry that is wrong"""


class FoamDict(dict):
    """Keyword -> value string or FoamDict, in the file's order; origin
    maps each keyword to the file that gave it (for messages)"""

    def __init__(self, name=""):
        super().__init__()
        self.name = name
        self.origin = {}


def stripComments(text):
    text = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)
    return re.sub(r"//[^\n]*", " ", text)


_TOKEN = re.compile(r'"[^"]*"|#\w+|[{};()\[\]]|[^\s{};()\[\]"]+')


def tokens(text):
    return _TOKEN.findall(stripComments(text))


def _join(toks):
    """The value of an entry as text: '(0 0 1)', 'yes', '"file.stl"'"""
    out = ""
    for t in toks:
        if out and not out.endswith(("(", "[")) and t not in (")", "]"):
            out += " "
        out += t
    return out


def _caseOf(fileName):
    """The case folder of a dictionary (the parent of system/ or
    constant/), for $FOAM_CASE"""
    d = os.path.dirname(os.path.abspath(fileName))
    while d != os.path.dirname(d):
        if os.path.basename(d) in ("system", "constant"):
            return os.path.dirname(d)
        d = os.path.dirname(d)
    return os.path.dirname(os.path.abspath(fileName))


def _includeName(word, fileName):
    name = word.strip('"')
    case = os.environ.get("FOAM_CASE") or _caseOf(fileName)
    name = name.replace("$FOAM_CASE", case).replace("${FOAM_CASE}", case)
    name = os.path.expandvars(name)
    if not os.path.isabs(name):
        name = os.path.join(os.path.dirname(fileName), name)
    return name


def _merge(d, key, value, fileName):
    old = d.get(key)
    if isinstance(old, FoamDict) and isinstance(value, FoamDict):
        for k, v in value.items():
            _merge(old, k, v, value.origin.get(k, fileName))
        return
    d.pop(key, None)
    d[key] = value
    d.origin[key] = fileName


def _parse(toks, i, d, fileName, depth, includes=True):
    """Entries from toks[i] into d until the closing brace; the index
    after it"""
    while i < len(toks):
        t = toks[i]
        if t == "}":
            if depth == 0:
                raise DictionaryError("%s: unmatched '}'" % fileName)
            return i + 1
        if t == ";":
            i += 1
            continue
        if t in ("#include", "#includeIfPresent", "#sinclude"):
            name = _includeName(toks[i + 1], fileName)
            if not includes:
                pass
            elif os.path.isfile(name):
                _readInto(name, d)
            elif t == "#include":
                raise DictionaryError("%s: cannot open #include %s"
                                      % (fileName, name))
            i += 2
            continue
        if i + 1 < len(toks) and toks[i + 1] == "{":
            sub = FoamDict(t)
            i = _parse(toks, i + 2, sub, fileName, depth + 1, includes)
            for k in sub:
                sub.origin.setdefault(k, fileName)
            _merge(d, t.strip('"'), sub, fileName)
            continue
        # keyword value ... ; (brackets may hold anything)
        j, level, value = i + 1, 0, []
        while j < len(toks) and not (toks[j] == ";" and level == 0):
            if toks[j] in ("(", "[", "{"):
                level += 1
            elif toks[j] in (")", "]", "}"):
                if level == 0:
                    break
                level -= 1
            value.append(toks[j])
            j += 1
        if t.startswith("#"):
            pass                            # other directives: ignored
        else:
            _merge(d, t.strip('"'), _join(value), fileName)
        i = j + 1 if j < len(toks) and toks[j] == ";" else j
    if depth > 0:
        raise DictionaryError("%s: missing '}'" % fileName)
    return i


def _readInto(fileName, d, includes=True):
    with open(fileName) as f:
        toks = tokens(f.read())
    _parse(toks, 0, d, fileName, 0, includes)


def readDict(fileName, header=False, includes=True):
    """The entries of a dictionary file (FoamFile left out unless header;
    the files it includes left out unless includes)"""
    if not os.path.isfile(fileName):
        raise DictionaryError("cannot open %s" % fileName)
    d = FoamDict(fileName)
    _readInto(fileName, d, includes)
    if not header:
        d.pop("FoamFile", None)
        d.origin.pop("FoamFile", None)
    return d


def lookup(d, scoped, default=None):
    """d["a"]["b"]["c"] for "a/b/c" (or "a.b.c"), default when missing"""
    for k in re.split(r"[/.](?=[A-Za-z_])", scoped):
        if not isinstance(d, dict) or k not in d:
            return default
        d = d[k]
    return d


def scalar(value):
    """A number from an entry's text ('0.2', '0.2;')"""
    return float(str(value).rstrip(";"))


def vector(value):
    return [float(v) for v in str(value).strip("()").split()]


def switch(value, where=""):
    """yes/no, on/off, true/false (OpenFOAM's Switch)"""
    v = str(value).strip().lower()
    if v in ("yes", "on", "true", "y", "t", "1"):
        return True
    if v in ("no", "off", "false", "n", "f", "0", "none"):
        return False
    raise DictionaryError("%s'%s' is not a switch (yes/no)"
                          % (where + ": " if where else "", value))


def checkKeywords(d, valid):
    """Every keyword of d must be one of valid: else DictionaryError naming
    the file, the keyword and the valid ones"""
    unknown = [k for k in d if k not in valid]
    if unknown:
        k = unknown[0]
        raise DictionaryError(
            "%s: unknown keyword '%s'%s\n    valid keywords: %s"
            % (d.origin.get(k, d.name), k,
               " (and %s)" % ", ".join("'%s'" % u for u in unknown[1:])
               if len(unknown) > 1 else "",
               " ".join(sorted(valid))))


def foamFileHeader(cls, location, obj):
    return HEADER + FOAMFILE % (cls, location, obj)


def writeDict(path, body, cls="dictionary", location=None):
    """An OpenFOAM dictionary file with the usual header and footer"""
    d = os.path.dirname(path)
    if d:
        os.makedirs(d, exist_ok=True)
    if location is None:
        location = os.path.basename(os.path.dirname(os.path.abspath(path)))
    with open(path, "w") as f:
        f.write(foamFileHeader(cls, location, os.path.basename(path)))
        f.write(body)
        f.write(FOOTER)
