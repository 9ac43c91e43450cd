//! The renderer against its scalar reference, the cache against full renders, geometry,
//! noise and config checks.

use super::render::{put_pixel, render_with, BandFn, Ctx, BACKGROUND, TILE};
use super::*;
use crate::shapes::{ray_hit, RayShape, Shape};
use nalgebra::{Isometry3, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

impl Ctx<'_> {
    /// The scalar tile loop the renderer had before its vectorised box kernel (commit
    /// dc442af): the oracle that the image stays bit-identical.
    fn band_reference(&self, ty: usize, rgb: &mut [u8], depth: &mut [u16]) {
        let rows = depth.len() / self.w;
        let mut best = [f32::INFINITY; TILE * TILE];
        let mut hit_id = [u32::MAX; TILE * TILE];
        let mut normal = [[0.0f32; 3]; TILE * TILE];
        let bs: Vec<f32> = (0..rows).map(|r| self.ray_b(ty * TILE + r)).collect();
        for tx in 0..self.tiles_x {
            let (list, x0, tw) = self.tile(tx, ty);
            let n = tw * rows;
            let as_: Vec<f32> = (0..tw).map(|c| self.ray_a(x0 + c)).collect();
            best[..n].fill(f32::INFINITY);
            hit_id[..n].fill(u32::MAX);
            let (mut candidates, mut tile_far) = (list.iter(), f32::INFINITY);
            while let Some((pi, p)) = self.next_candidate(&mut candidates, tile_far) {
                if let RayShape::Box(h) = p.shape {
                    // Branch-free slab test (most of the scene is boxes).
                    let o = p.origin;
                    for (r, &b) in bs.iter().enumerate() {
                        for (c, &a) in as_.iter().enumerate() {
                            let k = r * tw + c;
                            let d = p.dir(a, b);
                            let mut tn = [0.0f32; 3];
                            let mut tf = [0.0f32; 3];
                            for i in 0..3 {
                                let inv = 1.0 / d[i];
                                let t0 = (-h[i] - o[i]) * inv;
                                let t1 = (h[i] - o[i]) * inv;
                                tn[i] = t0.min(t1);
                                tf[i] = t0.max(t1);
                            }
                            let tmin = tn[0].max(tn[1]).max(tn[2]);
                            let tmax = tf[0].min(tf[1]).min(tf[2]);
                            if tmin <= tmax && tmin > 0.0 && tmin < best[k] {
                                let axis = if tn[0] >= tn[1] && tn[0] >= tn[2] {
                                    0
                                } else if tn[1] >= tn[2] {
                                    1
                                } else {
                                    2
                                };
                                let mut nrm = [0.0; 3];
                                nrm[axis] = if d[axis] > 0.0 { -1.0 } else { 1.0 };
                                best[k] = tmin;
                                hit_id[k] = pi;
                                normal[k] = nrm;
                            }
                        }
                    }
                } else {
                    for (r, &b) in bs.iter().enumerate() {
                        for (c, &a) in as_.iter().enumerate() {
                            let k = r * tw + c;
                            let d = p.dir(a, b);
                            if let Some((t, nrm)) = ray_hit(&p.shape, p.origin, d) {
                                if t < best[k] {
                                    best[k] = t;
                                    hit_id[k] = pi;
                                    normal[k] = nrm;
                                }
                            }
                        }
                    }
                }
                tile_far = best[..n].iter().fold(0.0f32, |m, x| m.max(*x));
            }
            for (r, &b) in bs.iter().enumerate() {
                for (c, &a) in as_.iter().enumerate() {
                    let k = r * tw + c;
                    let px = match self.prepared.get(hit_id[k] as usize) {
                        Some(p) => self.shade(p, best[k], normal[k], a, b),
                        None => (0, BACKGROUND),
                    };
                    put_pixel(rgb, depth, r * self.w + x0 + c, px);
                }
            }
        }
    }
}

/// Every pixel as the reference loop gives it, on the twin's real scenes (objects of each
/// split, the arm at rest and moved) and on random primitives of every kind at an odd
/// resolution (partial edge tiles, shapes crossing the near plane).
#[test]
fn image_is_bit_identical_to_the_scalar_reference() {
    use crate::objects::Split;
    use crate::world::{EpisodeSpec, Task, World, WorldConfig};
    let reference: BandFn = |c, ty, rgb, depth| c.band_reference(ty, rgb, depth);
    let same = |cam: &CameraConfig, scene: &[RenderPrimitive], what: &str| {
        let a = render(cam, scene, 2, 3).unwrap();
        let b = render_with(cam, scene, 1, 3, reference, true, None).unwrap();
        // Tiles left out by the cone test: the same image as with every tile of the box.
        let c = render_with(cam, scene, 1, 3, reference, false, None).unwrap();
        assert!(
            b == c,
            "{what}, camera {}: the tile cone test lost hits",
            cam.name
        );
        let diff = a
            .depth_mm
            .iter()
            .zip(&b.depth_mm)
            .filter(|(x, y)| x != y)
            .count();
        assert!(
            a == b,
            "{what}, camera {}: {diff} depth pixels differ",
            cam.name
        );
    };
    let mut w = World::with_default_robot(WorldConfig::default()).unwrap();
    for (i, split) in Split::ALL.iter().enumerate() {
        for object_index in [i, 7 + i] {
            // Whichever task the object has (some have only doors).
            let spec = |task| EpisodeSpec {
                split: *split,
                object_index,
                seed: i as u64,
                task,
            };
            let info = w
                .reset(spec(Task::OpenDrawer))
                .or_else(|_| w.reset(spec(Task::OpenDoor)))
                .unwrap();
            let size = if object_index == 0 {
                (640, 480)
            } else {
                (320, 240)
            };
            let rig = default_rig(
                info.point_indicator_m,
                Intrinsics::realsense(size.0, size.1),
            );
            let scene = w.render_scene();
            for cam in &rig {
                same(cam, &scene, &format!("{} #{object_index}", split.name()));
            }
            if object_index == i {
                // Arm moved towards the object, fingers closed.
                w.set_arm_command(&[0.3, 0.4, -0.2, -1.8, 0.2, 2.2, 0.5], &[])
                    .unwrap();
                w.set_gripper(0.0).unwrap();
                w.step(0.5);
                let scene = w.render_scene();
                for cam in &rig {
                    same(
                        cam,
                        &scene,
                        &format!("{} #{object_index} arm moved", split.name()),
                    );
                }
            }
        }
    }
    let mut rng = ChaCha8Rng::seed_from_u64(9);
    let mut scene = vec![];
    for i in 0..60 {
        let pose = Isometry3::new(
            Vector3::new(
                rng.random_range(-0.6..0.6),
                rng.random_range(-0.6..0.6),
                rng.random_range(-0.2..1.1),
            ),
            Vector3::new(
                rng.random_range(-3.0..3.0),
                rng.random_range(-3.0..3.0),
                rng.random_range(-3.0..3.0),
            ),
        );
        let (r, l) = (rng.random_range(0.01..0.15), rng.random_range(0.01..0.2));
        let shape = match i % 4 {
            0 => Shape::Box {
                half_m: Vector3::new(r, l, rng.random_range(0.01..0.3)),
            },
            1 => Shape::Sphere { radius_m: r },
            2 => Shape::Cylinder {
                radius_m: r,
                half_len_m: l,
            },
            _ => Shape::Capsule {
                radius_m: r,
                half_len_m: l,
            },
        };
        scene.push(RenderPrimitive {
            pose,
            shape,
            color: [(i * 4) as u8, 100, 200],
        });
    }
    let k = Intrinsics::realsense(203, 157);
    for (n, eye) in [[0.0, 0.0, 1.2], [0.9, 0.5, 0.6], [0.1, 0.1, 0.3]]
        .iter()
        .enumerate()
    {
        let cam = CameraConfig::looking_at(
            &format!("random{n}"),
            k,
            *eye,
            [0.0, 0.0, 0.2],
            [1.0, 0.0, 0.0],
        );
        same(&cam, &scene, "random primitives");
    }
}

/// Frame after frame, with the arm moving, depth noise on, an episode reset to another
/// object (a scene of another length) and a camera moved: the cached renderer gives
/// every frame exactly as a full render does, and casts only the changed tiles.
#[test]
fn cached_frames_are_bit_identical_to_full_renders() {
    use crate::objects::Split;
    use crate::world::{EpisodeSpec, Task, World, WorldConfig};
    let mut w = World::with_default_robot(WorldConfig::default()).unwrap();
    let spec = |object_index| EpisodeSpec {
        split: Split::Train,
        object_index,
        seed: 4,
        task: Task::OpenDrawer,
    };
    let info = w.reset(spec(0)).unwrap();
    let mut rig = default_rig(info.point_indicator_m, Intrinsics::realsense(320, 240));
    rig[1].noise = Some(DepthNoise {
        sigma_at_1m_m: 0.002,
        dropout_prob: 0.01,
    });
    let mut caches = vec![RenderCache::default(); rig.len()];
    let mut check = |rig: &[CameraConfig], scene: &[RenderPrimitive], seed: u64| {
        rig.iter()
            .zip(&mut caches)
            .map(|(cam, cache)| {
                let cached = render_cached(cam, scene, 2, seed, cache).unwrap();
                assert!(
                    cached == render(cam, scene, 2, seed).unwrap(),
                    "camera {}",
                    cam.name
                );
                cache.last_tiles_cast()
            })
            .collect::<Vec<_>>()
    };
    let full = check(&rig, &w.render_scene(), 1);
    assert!(full.iter().all(|(cast, all)| cast == all && *all > 0));
    // Nothing moved: nothing is cast (the noise still differs per seed).
    let still = check(&rig, &w.render_scene(), 2);
    assert!(still.iter().all(|(cast, _)| *cast == 0), "{still:?}");
    w.set_arm_command(&[0.3, 0.4, -0.2, -1.8, 0.2, 2.2, 0.5], &[])
        .unwrap();
    let mut partial = false;
    for k in 0..6 {
        w.step(0.1);
        let cast = check(&rig, &w.render_scene(), 3 + k);
        partial |= cast.iter().any(|(c, all)| *c > 0 && c < all);
    }
    assert!(partial, "a moving arm recasts only part of an image");
    let before = w.render_scene().len();
    w.reset(spec(1)).unwrap();
    assert_ne!(w.render_scene().len(), before);
    check(&rig, &w.render_scene(), 10);
    rig[0].position_m[2] += 0.05;
    let moved = check(&rig, &w.render_scene(), 11);
    assert_eq!(moved[0].0, moved[0].1, "a moved camera is cast whole");
}

/// A camera 1 m above a large box whose top is z = 0, looking straight down, and the box.
fn above_a_plane(k: Intrinsics) -> (CameraConfig, RenderPrimitive) {
    let cam = CameraConfig::looking_at("t", k, [0.0, 0.0, 1.0], [0.0, 0.0, 0.0], [1.0, 0.0, 0.0]);
    let plane = RenderPrimitive {
        pose: Isometry3::translation(0.0, 0.0, -0.05),
        shape: Shape::Box {
            half_m: Vector3::new(5.0, 5.0, 0.05),
        },
        color: [200, 10, 10],
    };
    (cam, plane)
}

#[test]
fn plane_depth_is_exact_and_projection_matches() {
    let k = Intrinsics::realsense(64, 48);
    let (cam, plane) = above_a_plane(k);
    let cube = RenderPrimitive {
        pose: Isometry3::translation(0.1, 0.0, 0.1),
        shape: Shape::Box {
            half_m: Vector3::new(0.05, 0.05, 0.1),
        },
        color: [10, 200, 10],
    };
    let f = render(&cam, &[plane, cube], 2, 0).unwrap();
    let single = render(&cam, &[plane, cube], 1, 0).unwrap();
    assert_eq!(f, single, "thread count must not change the image");
    let pose = cam.pose();
    for v in 0..48 {
        for u in 0..64 {
            let d = f.depth_mm[v * 64 + u];
            let p = pose * deproject(&k, u as u32, v as u32, d).unwrap();
            // On the cube surface: inside the box grown by the depth quantisation, on a face.
            let tol = 1.5e-3;
            let rel = [p.x - 0.1, p.y, p.z - 0.1];
            let half = [0.05, 0.05, 0.1];
            let inside = (0..3).all(|i| rel[i].abs() <= half[i] + tol);
            let on_face = (0..3).any(|i| (rel[i].abs() - half[i]).abs() <= tol);
            let on_plane = p.z.abs() < tol;
            assert!((inside && on_face) || on_plane, "pixel {u},{v} -> {p:?}");
        }
    }
    // Image centre sees the plane at exactly 1 m (half-pixel offset: still within 1 mm).
    assert_eq!(f.depth_mm[24 * 64 + 31], 1000);
    // The cube top (x = 0.1) appears above the image centre: image up is base +x.
    let cube_px = 24 * 64 + 32;
    let v_cube = (k.cy - k.fy * 0.1 / 0.8).round() as usize;
    assert_eq!(f.depth_mm[v_cube * 64 + 32], 800);
    assert!(f.depth_mm[cube_px] == 1000 || f.depth_mm[cube_px] == 800);
}

#[test]
fn noise_is_off_by_default_and_seeded_when_on() {
    let (mut cam, plane) = above_a_plane(Intrinsics::realsense(32, 24));
    let clean = render(&cam, &[plane], 1, 0).unwrap();
    assert!(clean.depth_mm.iter().all(|d| (990..=1010).contains(d)));
    cam.noise = Some(DepthNoise {
        sigma_at_1m_m: 0.01,
        dropout_prob: 0.1,
    });
    let a = render(&cam, &[plane], 1, 5).unwrap();
    assert_eq!(
        a,
        render(&cam, &[plane], 2, 5).unwrap(),
        "same seed, same noise"
    );
    assert_ne!(a, render(&cam, &[plane], 1, 6).unwrap());
    let dropped = a.depth_mm.iter().filter(|d| **d == 0).count();
    assert!(
        dropped > 20 && dropped < 150,
        "about 10% of 768 dropped: {dropped}"
    );
    assert_eq!(a.rgb, clean.rgb, "noise only touches depth");
}

#[test]
fn rejects_bad_config() {
    let mut cam = CameraConfig::looking_at(
        "t",
        Intrinsics::realsense(64, 48),
        [0.0; 3],
        [1.0, 0.0, 0.0],
        [0.0, 0.0, 1.0],
    );
    cam.intrinsics.fx = f64::NAN;
    assert!(render(&cam, &[], 1, 0).is_err());
}
