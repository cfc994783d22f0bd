# benign: non-ASCII identifiers: German, Greek, and an NFKC ligature
# expect: ok
# class: benign
# args: {"höhe": 0.35}
from typing import List


def f(CF: CoordFrame, höhe: float = 0.4, breite: float = 0.3) -> List[Part]:
    α = 0.5
    β = α * 2
    Δx = CF.width * α / 4
    größe = [höhe, breite]
    λ_faktor = 1.5
    ﬁ_anzahl = 2
    teile = []
    for ι, h in enumerate(größe):
        teile.append(make_part(f"teil{ι}", breite * β, h * λ_faktor, 0.1 * fi_anzahl,
                               CF.x_pos + ι * Δx, CF.y_pos, CF.z_pos))
    return teile
