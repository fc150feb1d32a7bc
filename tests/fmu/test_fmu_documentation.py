"""documentation/ of the FMU: index.html made from modelDescription.xml (every
variable with causality, unit, start and range, the sign convention, the
platforms, the model's origin) and the licences; and the packing step's
refusal of a <SourceFiles> list that differs from what the binary is built from."""

import subprocess
import sys
import zipfile
from html.parser import HTMLParser
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
PACKER = ROOT / "fmu_src" / "pack_fmu.py"
EIGEN_COPYRIGHT = Path("/usr/share/doc/libeigen3-dev/copyright")  # Debian's libeigen3-dev


class Tables(HTMLParser):
    """The text of every table cell, row by row, and all the text."""

    def __init__(self):
        super().__init__()
        self.rows, self.text, self._row, self._cell = [], [], None, None

    def handle_starttag(self, tag, attrs):
        if tag == "tr":
            self._row = []
        elif tag in ("td", "th"):
            self._cell = []

    def handle_endtag(self, tag):
        if tag in ("td", "th") and self._cell is not None:
            self._row.append("".join(self._cell).strip())
            self._cell = None
        elif tag == "tr" and self._row is not None:
            self.rows.append(self._row)
            self._row = None

    def handle_data(self, data):
        self.text.append(data)
        if self._cell is not None:
            self._cell.append(data)


def read_member(fmu_path, name):
    with zipfile.ZipFile(fmu_path) as z:
        return z.read(name)


def parsed_index(fmu_path):
    page = Tables()
    page.feed(read_member(fmu_path, "documentation/index.html").decode("utf-8"))
    return page


def test_every_variable_is_documented_as_the_xml_says(fmu_path, model_description):
    # fmpy's reader of the XML, not the generator's: two readers must agree.
    page = parsed_index(fmu_path)
    header = next(r for r in page.rows if r and r[0] == "name")
    rows = {r[0]: dict(zip(header, r)) for r in page.rows if r and r[0] != "name" and len(r) == len(header)}
    assert set(rows) == {v.name for v in model_description.modelVariables}
    for v in model_description.modelVariables:
        row = rows[v.name]
        assert row["causality"] == v.causality, v.name
        assert row["variability"] == v.variability, v.name
        assert row["type"] == v.type, v.name
        assert row["unit"] == (v.unit or ""), v.name
        assert row["value reference"] == str(v.valueReference), v.name
        start = "" if v.start is None else str(v.start)
        if v.type == "Real" and start:
            assert float(row["start"]) == float(start), v.name
        else:
            assert row["start"].lower() == start.lower(), v.name
        if v.min is not None or v.max is not None:
            assert row["range"] == f"[{v.min if v.min is not None else '-inf'}, {v.max if v.max is not None else 'inf'}]"
        else:
            assert row["range"] == ""


def test_index_states_sign_convention_platforms_and_origin(fmu_path):
    text = " ".join(" ".join(parsed_index(fmu_path).text).split())
    assert "positive upward" in text and "gravity pulls u negative" in text
    assert "binaries/linux64" in text and "binaries/win64" in text and "fmpy compile" in text
    assert "Dynamic responses of axially moving telescopic mechanism" in text  # the paper
    assert "BSD 2-Clause" in text and "Mozilla Public License 2.0" in text


def test_licences_are_shipped(fmu_path):
    assert read_member(fmu_path, "documentation/licenses/LICENSE.txt") == (ROOT / "LICENSE").read_bytes()
    assert (ROOT / "LICENSE").read_text().startswith("BSD 2-Clause License")
    eigen = read_member(fmu_path, "documentation/licenses/Eigen-copyright.txt")
    assert eigen == EIGEN_COPYRIGHT.read_bytes()
    assert b"Mozilla Public License Version 2.0" in eigen


def pack(tmp_path, xml_text):
    xml = tmp_path / "modelDescription.xml"
    xml.write_text(xml_text)
    out = tmp_path / "out.fmu"
    # the FMI 2.0 FMU's translation units: all but the FMI 3.0 wrapper (fmu_src/fmi3) and the other models
    others = {"fmi3", "truck_chassis", "drive_profile"}
    compiled = [str(p) for p in sorted((ROOT / "fmu_src").rglob("*.cpp")) if not others & set(p.parts)]
    args = [sys.executable, str(PACKER), "--model-description", str(xml), "--out", str(out)]
    for c in compiled:
        args += ["--compiled", c]
    return subprocess.run(args, capture_output=True, text=True), out


def test_packing_refuses_a_source_list_without_a_compiled_file(tmp_path):
    text = (ROOT / "modelDescription.xml").read_text().replace('<File name="newmark.cpp"/>', "", 1)
    done, out = pack(tmp_path, text)
    assert done.returncode != 0
    assert "does not list newmark.cpp" in done.stderr and len(done.stderr.strip().splitlines()) == 1
    assert not out.exists() and list(tmp_path.glob("*.tmp")) == []


def test_packing_refuses_a_source_list_naming_a_file_not_compiled(tmp_path):
    text = (ROOT / "modelDescription.xml").read_text().replace(
        '<File name="newmark.cpp"/>', '<File name="newmark.cpp"/><File name="vehicle.cpp"/>', 1)
    done, out = pack(tmp_path, text)
    assert done.returncode != 0 and "lists vehicle.cpp" in done.stderr
    assert not out.exists()


def test_packing_the_project_source_list_succeeds(tmp_path):
    done, out = pack(tmp_path, (ROOT / "modelDescription.xml").read_text())
    assert done.returncode == 0, done.stderr
    with zipfile.ZipFile(out) as z:
        assert "sources/model.cpp" in z.namelist()
