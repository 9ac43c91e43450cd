//! Primitive collision/render shapes and analytic ray intersection in the shape frame.
//! Cylinders and capsules run along their local z axis (URDF convention).

use nalgebra::Vector3;

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Shape {
    Box { half_m: Vector3<f64> },
    Sphere { radius_m: f64 },
    Cylinder { radius_m: f64, half_len_m: f64 },
    Capsule { radius_m: f64, half_len_m: f64 },
}

impl Shape {
    /// Radius of a sphere about the shape origin that contains the shape.
    pub fn bounding_radius(&self) -> f64 {
        match *self {
            Shape::Box { half_m } => half_m.norm(),
            Shape::Sphere { radius_m } => radius_m,
            Shape::Cylinder {
                radius_m,
                half_len_m,
            } => (radius_m * radius_m + half_len_m * half_len_m).sqrt(),
            Shape::Capsule {
                radius_m,
                half_len_m,
            } => radius_m + half_len_m,
        }
    }

    /// Half extents of the local axis-aligned box.
    pub fn half_extents(&self) -> Vector3<f64> {
        match *self {
            Shape::Box { half_m } => half_m,
            Shape::Sphere { radius_m } => Vector3::repeat(radius_m),
            Shape::Cylinder {
                radius_m,
                half_len_m,
            } => Vector3::new(radius_m, radius_m, half_len_m),
            Shape::Capsule {
                radius_m,
                half_len_m,
            } => Vector3::new(radius_m, radius_m, half_len_m + radius_m),
        }
    }

    /// A capsule that contains a sphere, cylinder or capsule, as (half length along z, radius);
    /// None for a box.
    pub fn bounding_capsule(&self) -> Option<(f64, f64)> {
        match *self {
            Shape::Box { .. } => None,
            Shape::Sphere { radius_m } => Some((0.0, radius_m)),
            Shape::Cylinder {
                radius_m,
                half_len_m,
            }
            | Shape::Capsule {
                radius_m,
                half_len_m,
            } => Some((half_len_m, radius_m)),
        }
    }

    pub fn is_valid(&self) -> bool {
        let ok = |x: f64| x.is_finite() && x > 0.0;
        match *self {
            Shape::Box { half_m } => half_m.iter().all(|x| ok(*x)),
            Shape::Sphere { radius_m } => ok(radius_m),
            Shape::Cylinder {
                radius_m,
                half_len_m,
            }
            | Shape::Capsule {
                radius_m,
                half_len_m,
            } => ok(radius_m) && ok(half_len_m),
        }
    }
}

/// f32 copy of a shape for the ray caster.
#[derive(Clone, Copy, Debug)]
pub(crate) enum RayShape {
    Box([f32; 3]),
    Sphere(f32),
    Cylinder(f32, f32),
    Capsule(f32, f32),
}

impl From<&Shape> for RayShape {
    fn from(s: &Shape) -> Self {
        match *s {
            Shape::Box { half_m } => {
                RayShape::Box([half_m.x as f32, half_m.y as f32, half_m.z as f32])
            }
            Shape::Sphere { radius_m } => RayShape::Sphere(radius_m as f32),
            Shape::Cylinder {
                radius_m,
                half_len_m,
            } => RayShape::Cylinder(radius_m as f32, half_len_m as f32),
            Shape::Capsule {
                radius_m,
                half_len_m,
            } => RayShape::Capsule(radius_m as f32, half_len_m as f32),
        }
    }
}

#[cfg(test)]
#[inline]
fn sphere_hit(o: [f32; 3], d: [f32; 3], c: [f32; 3], r: f32) -> Option<(f32, [f32; 3])> {
    let oc = [o[0] - c[0], o[1] - c[1], o[2] - c[2]];
    let a = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    let b = oc[0] * d[0] + oc[1] * d[1] + oc[2] * d[2];
    let cc = oc[0] * oc[0] + oc[1] * oc[1] + oc[2] * oc[2] - r * r;
    let disc = b * b - a * cc;
    if disc < 0.0 {
        return None;
    }
    let t = (-b - disc.sqrt()) / a;
    if t <= 0.0 {
        return None;
    }
    let p = [oc[0] + t * d[0], oc[1] + t * d[1], oc[2] + t * d[2]];
    Some((t, p))
}

/// The round side (radius `r`, half length `hl` along z) of a cylinder or capsule.
#[cfg(test)]
fn side_hit(o: [f32; 3], d: [f32; 3], r: f32, hl: f32) -> Option<(f32, [f32; 3])> {
    let a = d[0] * d[0] + d[1] * d[1];
    let b = o[0] * d[0] + o[1] * d[1];
    let c = o[0] * o[0] + o[1] * o[1] - r * r;
    let disc = b * b - a * c;
    let t = (-b - disc.sqrt()) / a;
    let z = o[2] + t * d[2];
    (a > 0.0 && disc >= 0.0 && t > 0.0 && z.abs() <= hl)
        .then(|| (t, [o[0] + t * d[0], o[1] + t * d[1], 0.0]))
}

/// Closest hit `t > 0` of the ray `o + t d` (shape frame, d need not be unit) and the local
/// normal (not normalised). Rays starting inside a shape report no hit. The scalar reference
/// that the renderer's tile kernels are checked against, bit for bit.
#[cfg(test)]
pub(crate) fn ray_hit(shape: &RayShape, o: [f32; 3], d: [f32; 3]) -> Option<(f32, [f32; 3])> {
    match *shape {
        RayShape::Box(h) => {
            let mut tmin = f32::NEG_INFINITY;
            let mut tmax = f32::INFINITY;
            let mut axis = 0usize;
            for i in 0..3 {
                let inv = 1.0 / d[i];
                let mut t0 = (-h[i] - o[i]) * inv;
                let mut t1 = (h[i] - o[i]) * inv;
                if t0 > t1 {
                    std::mem::swap(&mut t0, &mut t1);
                }
                if t0 > tmin {
                    tmin = t0;
                    axis = i;
                }
                tmax = tmax.min(t1);
            }
            if tmin > tmax || tmin <= 0.0 || !tmin.is_finite() {
                return None;
            }
            let mut n = [0.0; 3];
            n[axis] = if d[axis] > 0.0 { -1.0 } else { 1.0 };
            Some((tmin, n))
        }
        RayShape::Sphere(r) => sphere_hit(o, d, [0.0; 3], r),
        RayShape::Cylinder(r, hl) => {
            let mut best = side_hit(o, d, r, hl);
            // Caps
            if d[2] != 0.0 {
                for s in [-1.0f32, 1.0] {
                    let t = (s * hl - o[2]) / d[2];
                    if t > 0.0 && best.is_none_or(|(bt, _)| t < bt) {
                        let x = o[0] + t * d[0];
                        let y = o[1] + t * d[1];
                        if x * x + y * y <= r * r {
                            best = Some((t, [0.0, 0.0, s]));
                        }
                    }
                }
            }
            best
        }
        RayShape::Capsule(r, hl) => {
            let mut best = side_hit(o, d, r, hl);
            for s in [-1.0f32, 1.0] {
                if let Some((t, n)) = sphere_hit(o, d, [0.0, 0.0, s * hl], r) {
                    if best.is_none_or(|(bt, _)| t < bt) {
                        best = Some((t, n));
                    }
                }
            }
            best
        }
    }
}

/// [`ray_hit`] for a sphere, cylinder or capsule (not a box) without branches, so that a loop
/// over pixels vectorises: whether it hits, `t` and the normal. The same operations in the same
/// order as `ray_hit`, so the same bits where it hits.
#[inline(always)]
pub(crate) fn curved_hit(shape: RayShape, o: [f32; 3], d: [f32; 3]) -> (bool, f32, [f32; 3]) {
    // sphere_hit, with its two early returns as a mask.
    let sphere = |c: [f32; 3], r: f32| {
        let oc = [o[0] - c[0], o[1] - c[1], o[2] - c[2]];
        let a = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
        let b = oc[0] * d[0] + oc[1] * d[1] + oc[2] * d[2];
        let cc = oc[0] * oc[0] + oc[1] * oc[1] + oc[2] * oc[2] - r * r;
        let disc = b * b - a * cc;
        let t = (-b - disc.sqrt()) / a;
        // Negated as ray_hit's early returns are (a NaN there returns a hit; here too).
        #[allow(clippy::neg_cmp_op_on_partial_ord)]
        let ok = !(disc < 0.0) & !(t <= 0.0);
        (
            ok,
            t,
            [oc[0] + t * d[0], oc[1] + t * d[1], oc[2] + t * d[2]],
        )
    };
    // The round side of a cylinder or capsule.
    let side = |r: f32, hl: f32| {
        let a = d[0] * d[0] + d[1] * d[1];
        let b = o[0] * d[0] + o[1] * d[1];
        let c = o[0] * o[0] + o[1] * o[1] - r * r;
        let disc = b * b - a * c;
        let t = (-b - disc.sqrt()) / a;
        let z = o[2] + t * d[2];
        let ok = (a > 0.0) & (disc >= 0.0) & (t > 0.0) & (z.abs() <= hl);
        (ok, t, [o[0] + t * d[0], o[1] + t * d[1], 0.0])
    };
    let pick = |best: (bool, f32, [f32; 3]), take: bool, t: f32, n: [f32; 3]| {
        if take {
            (true, t, n)
        } else {
            best
        }
    };
    match shape {
        RayShape::Sphere(r) => sphere([0.0; 3], r),
        RayShape::Cylinder(r, hl) => {
            let mut best = side(r, hl);
            for s in [-1.0f32, 1.0] {
                let t = (s * hl - o[2]) / d[2];
                let x = o[0] + t * d[0];
                let y = o[1] + t * d[1];
                let take =
                    (d[2] != 0.0) & (t > 0.0) & (!best.0 | (t < best.1)) & (x * x + y * y <= r * r);
                best = pick(best, take, t, [0.0, 0.0, s]);
            }
            best
        }
        RayShape::Capsule(r, hl) => {
            let mut best = side(r, hl);
            for s in [-1.0f32, 1.0] {
                let (ok, t, n) = sphere([0.0, 0.0, s * hl], r);
                best = pick(best, ok & (!best.0 | (t < best.1)), t, n);
            }
            best
        }
        RayShape::Box(_) => (false, f32::INFINITY, [0.0; 3]),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn box_and_cylinder_hits() {
        let b = RayShape::Box([0.5, 0.5, 0.5]);
        let (t, n) = ray_hit(&b, [0.0, 0.0, -2.0], [0.0, 0.0, 1.0]).unwrap();
        assert!((t - 1.5).abs() < 1e-6 && n == [0.0, 0.0, -1.0]);
        assert!(ray_hit(&b, [2.0, 0.0, -2.0], [0.0, 0.0, 1.0]).is_none());
        let c = RayShape::Cylinder(0.1, 0.3);
        let (t, _) = ray_hit(&c, [-1.0, 0.0, 0.0], [1.0, 0.0, 0.0]).unwrap();
        assert!((t - 0.9).abs() < 1e-6);
        let (t, n) = ray_hit(&c, [0.05, 0.0, 1.0], [0.0, 0.0, -2.0]).unwrap();
        assert!((t - 0.35).abs() < 1e-6 && n == [0.0, 0.0, 1.0]);
        let s = RayShape::Capsule(0.1, 0.3);
        let (t, _) = ray_hit(&s, [0.0, 0.0, 1.0], [0.0, 0.0, -1.0]).unwrap();
        assert!((t - 0.6).abs() < 1e-6);
    }
}
