"""str(Diagnostic) is the rendered diagnostic (header, source line with caret, hint), as the
CLI prints it, not the dataclass repr."""
import pytest

from shapedsl.diagnostics import Diagnostic, Severity, ShapeDSLError, Span, error, read_source
from shapedsl.library import load_library


def test_str_renders_header_source_line_and_hint(tmp_path):
    f = tmp_path / "lib.py"
    f.write_text("\ufeffx = 1\r\ny = undefined_name + 1\r\n")
    d = error("SD301", Span(str(f), 2, 5, 2, 19), "name 'undefined_name' is not defined", "define it")
    text = str(d)
    assert text == d.render(read_source(str(f)))
    assert text.splitlines() == [
        f"{f}:2:5: SD301 error: name 'undefined_name' is not defined",
        "    2 | y = undefined_name + 1",
        "      |     ^^^^^^^^^^^^^^",
        "      = hint: define it"]
    assert "Diagnostic(" not in text and f"{d}" == text


def test_str_without_a_readable_file_is_the_header_and_hint(tmp_path):
    d = Diagnostic("SD301", Severity.WARNING, Span(str(tmp_path / "gone.py"), 3, 1, 3, 2), "m")
    assert str(d) == f"{tmp_path / 'gone.py'}:3:1: SD301 warning: m"


def test_diagnostics_of_a_real_error_print_with_their_caret(tmp_path):
    f = tmp_path / "bad.py"
    f.write_text("def f(:\n    pass\n")
    with pytest.raises(ShapeDSLError) as info:
        load_library(str(f))
    d = info.value.diagnostics[0]
    assert str(d).startswith(f"{f}:1:") and "| def f(:" in str(d) and "^" in str(d)
