#!/usr/bin/env python3
"""The ball-lens case's reference luminance by exact ray tracing (numpy; Debian's python3-numpy).

The paraxial closed form (closed_forms.py) takes the sun's image as a uniform disc of radius
f tan(alpha) holding all the flux through the stop. The real lens is aberrated: at the paraxial
focus the centre of the image, where the camera looks, is 0.6 % brighter than that. This traces
sun rays (uniform over the 2 mm square stop and the 0.533 deg disc) through the sphere with
Snell's law and the unpolarised Fresnel transmittance at both surfaces onto the receiver plane,
and averages the illuminance over the patch the camera sees (its pixels' rays, uniform in the
image plane). Rays reflected inside the ball are left out: (R ~ 0.04)^2 of the flux, spread far
beyond the 0.04 mm receiver. Prints the luminance rho E / pi and its Monte Carlo standard error.
"""
import math

import numpy as np

R, N_GLASS, Z_STOP, Z_RECEIVER = 0.01, 1.5, 0.012, -0.015
ALPHA, E_SUN, RHO, STOP = math.radians(0.533 / 2), 1e5, 0.5, 2e-3


def fresnel(ci, eta):
    s2 = eta * eta * (1 - ci * ci)
    ct = np.sqrt(np.maximum(0, 1 - s2))
    rs = (eta * ci - ct) / (eta * ci + ct)
    rp = (ci - eta * ct) / (ci + eta * ct)
    return np.where(s2 >= 1, 1.0, 0.5 * (rs * rs + rp * rp))


def refract(d, nrm, eta):
    ci = -np.sum(d * nrm, 1)
    t = eta * d + (eta * ci - np.sqrt(np.maximum(0, 1 - eta * eta * (1 - ci * ci))))[:, None] * nrm
    return t / np.linalg.norm(t, axis=1)[:, None], ci


def sphere_hit(o, d, far):
    b = np.sum(o * d, 1)
    s = np.sqrt(np.maximum(0, b * b - (np.sum(o * o, 1) - R * R)))
    return o + (-b + s if far else -b - s)[:, None] * d


def trace(rng, m):
    """Receiver-plane points and weights of m sun rays through the stop."""
    x, y = rng.uniform(-STOP / 2, STOP / 2, (2, m))
    cos_t = 1 - rng.uniform(0, 1, m) * (1 - math.cos(ALPHA))
    sin_t, phi = np.sqrt(1 - cos_t**2), rng.uniform(0, 2 * math.pi, m)
    d = np.stack([sin_t * np.cos(phi), sin_t * np.sin(phi), -cos_t], 1)
    p1 = sphere_hit(np.stack([x, y, np.full(m, Z_STOP)], 1), d, False)
    t1, ci1 = refract(d, p1 / R, 1 / N_GLASS)
    p2 = sphere_hit(p1, t1, True)
    t2, ci2 = refract(t1, -p2 / R, N_GLASS)
    w = (1 - fresnel(ci1, 1 / N_GLASS)) * (1 - fresnel(ci2, N_GLASS))
    q = p2 + ((Z_RECEIVER - p2[:, 2]) / t2[:, 2])[:, None] * t2
    return q[:, :2], w


def footprint(rng, k):
    """Receiver points of the camera's pixel rays (ball_lens_focus.json's camera)."""
    cam, look, up = np.array([0.003, 0, -0.013]), np.array([0, 0, -0.015]), np.array([0, 0, 1.0])
    fwd = (look - cam) / np.linalg.norm(look - cam)
    right = np.cross(fwd, up)
    right /= np.linalg.norm(right)
    upv = np.cross(right, fwd)
    a, b = rng.uniform(-1, 1, (2, k)) * math.tan(math.radians(0.2))
    d = fwd[None, :] + a[:, None] * right[None, :] + b[:, None] * upv[None, :]
    return cam[None, :2] + ((Z_RECEIVER - cam[2]) / d[:, 2])[:, None] * d[:, :2]


def main():
    rng = np.random.default_rng(20261221)
    foot = footprint(rng, 400000)
    bx = np.linspace(foot[:, 0].min() - 2e-6, foot[:, 0].max() + 2e-6, 61)
    by = np.linspace(foot[:, 1].min() - 2e-6, foot[:, 1].max() + 2e-6, 41)
    ix = np.clip(np.searchsorted(bx, foot[:, 0]) - 1, 0, 59)
    iy = np.clip(np.searchsorted(by, foot[:, 1]) - 1, 0, 39)
    cell = (bx[1] - bx[0]) * (by[1] - by[0])
    batches = []
    for _ in range(20):
        m = 4_000_000
        q, w = trace(rng, m)
        h, _, _ = np.histogram2d(q[:, 0], q[:, 1], bins=[bx, by], weights=w)
        e = E_SUN * STOP * STOP * h / m / cell
        batches.append(RHO * e[ix, iy].mean() / math.pi)
    b = np.array(batches)
    print("ball lens focusing the sun (caustic): L = %.6g cd/m2 +- %.2g (MC standard error)"
          % (b.mean(), b.std(ddof=1) / math.sqrt(len(b))))


if __name__ == "__main__":
    main()
