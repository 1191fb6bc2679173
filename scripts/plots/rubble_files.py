"""Opening rubble's output files in the plot scripts. Each file names its format and version
("rubble-timeseries-1", engine/include/rubble/engine/io/file_format.hpp) and the build that wrote it;
a format these scripts do not know is refused with the file, the format and that build named."""
import json
import pathlib

import h5py

SUMMARY = "rubble-summary-1"
TIMESERIES = "rubble-timeseries-1"
FIELDS = "rubble-fields-1"
MESH = "rubble-mesh-1"
ANALYSIS = "rubble-analysis-1"
FLUME = "rubble-flume-1"
CONVERGENCE = "rubble-convergence-1"


class FormatError(Exception):
    """A file of another format (or none): the message names the file, what it is and what is read."""


def _text(value):
    return value.decode() if isinstance(value, bytes) else ("" if value is None else str(value))


def _require(path, found, expected, version, commit):
    if found == expected:
        return
    writer = f"; it was written by rubble {version} (commit {commit})" if version else ""
    if not found:
        raise FormatError(f"{path}: names no format (expected \"{expected}\"); is it a rubble file?")
    raise FormatError(f"{path}: format \"{found}\" is not one this script reads (\"{expected}\"){writer}")


def open_h5(path, expected):
    """The HDF5 file at path, open for reading, once its root attribute "format" is `expected`."""
    f = h5py.File(pathlib.Path(path), "r")
    try:
        _require(path, _text(f.attrs.get("format")), expected, _text(f.attrs.get("rubble_version")),
                 _text(f.attrs.get("rubble_commit")))
    except FormatError:
        f.close()
        raise
    return f


def load_json(path, expected):
    """The JSON document at path, once its "format" is `expected`."""
    document = json.loads(pathlib.Path(path).read_text())
    _require(path, document.get("format", ""), expected, document.get("rubble_version", ""),
             document.get("rubble_commit", ""))
    return document


def run(main):
    """main()'s exit code; a FormatError is printed on one line and gives exit 2 (bad input)."""
    import sys
    try:
        return main()
    except FormatError as e:
        print(f"{pathlib.Path(sys.argv[0]).stem}: {e}", file=sys.stderr)
        return 2
