"""Margin rows M.* in the Python module's certify (issue 13): a threshold in margins.thresholds adds
the row (evidence simulated), require=[...] can name it, and the verdict follows it (the failing
side is tested through the CLI, tests/apps/margin_gate_cli_test.cc, on the same function)."""
import math

import quadcert

from conftest import S2


def _small_s2(threshold: float) -> str:
    text = S2.read_text().replace("horizon: 10.0", "horizon: 3.0")
    # the shipped margins: section (up to the next top-level key) is replaced by a small one
    start = text.index("\nmargins:")
    end = text.index("\nworst_case:", start)
    text = text[:start] + text[end:]
    return text + (
        "\ncertify:\n  direct: {samples: 100, starts: 1, max_iter: 5}\n"
        "margins:\n  controller: fdoacm\n  margins: [disturbance]\n  scan_points: 4\n"
        f"  thresholds: {{disturbance: {threshold}}}\n"
    )


def test_margin_row_gates_the_certificate():
    cfg = quadcert.loads(_small_s2(1.0), "small_s2.yaml")
    cert = quadcert.certify(cfg, require=["M.disturbance"])
    rows = [c for c in cert.checks if c.id == "M.disturbance"]
    assert len(rows) == 1
    m = rows[0]
    assert m.evidence == "simulated" and m.channel == "all" and m.required
    assert m.value > 1.0 and math.isclose(m.margin, m.value - 1.0)
    assert m.holds and cert.certified
    assert cert.policy == ["M.disturbance"]
    assert sum(c.required for c in cert.checks) == 1
