"""What the wave cases read from a gauge's series: the crest of a passing wave."""
import numpy as np


def crest(t, eta, expected):
    """Time and height of the vertex of the least-squares parabola through the
    samples within 0.1 s of the highest one within 0.5 s of the expected
    crest time (so that a wave reflected later is not taken for the incident
    one); the highest sample itself where the parabola opens upward."""
    k = int(np.argmax(np.where(np.abs(t - expected) <= 0.5, eta, -np.inf)))
    near = np.abs(t - t[k]) <= 0.1 + 1e-9
    a, b, c = np.polyfit(t[near] - t[k], eta[near], 2)
    if a >= 0.0:
        return t[k], eta[k]
    s = -b / (2.0 * a)
    return t[k] + s, c - b * b / (4.0 * a)


def still_level(t, eta, front, window=0.3):
    """A gauge's mean reading over the `window` seconds before `front`, the
    time the wave reaches it: the still-water level the wave is measured from
    (the free surface settles as a run starts, so a level read elsewhere or
    earlier would count the settling as wave height)."""
    return eta[(t >= front - window) & (t <= front)].mean()
