"""dempsph: the Python helpers of dempsphFoam's tutorials and case tests.

    dictionary      OpenFOAM dictionaries: reading (with #include and
                    #includeIfPresent), checking keywords, writing with the
                    usual header
    fields          ascii and binary IOFields of the time folders, the time
                    folders of a case, grains copied to a state at rest
    postProcessing  the .dat logs of the function objects
                    (postProcessing/<name>/<startTime>/*.dat)
    stl             ASCII STL: boxes, plates, any list of triangles
    cli             argparse command lines in OpenFOAM's style (-help,
                    -case)

Python 3 with numpy (Debian's /usr/bin/python3); matplotlib only where a
script plots.  A script finds the package with

    sys.path.insert(0, os.path.join(os.environ.get("DEMPSPH_PROJECT_DIR")
                    or <project root relative to the script>, "python"))

(etc/bashrc sets DEMPSPH_PROJECT_DIR).
"""
