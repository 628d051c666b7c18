//! A cube map of directions: the sphere of directions cut into [`CELLS`] cells through the
//! faces of a cube, each face a [`SIDE`] x [`SIDE`] grid. A table over the cells answers "which
//! vertex (or face) of this hull is best toward `d`" for the cell's centre direction, a start
//! an edge or two from the answer for any `d` in the cell.

use nalgebra::Vector3;

/// Cells per side of each face of the cube.
pub const SIDE: usize = 16;

/// Cells in all.
pub const CELLS: usize = 6 * SIDE * SIDE;

/// The cell that `dir` points through: the face of its largest component, then its other two
/// components over that one, in [`SIDE`] steps each. Any `dir` gives a cell (a zero or NaN one,
/// some cell of the first face).
pub fn cell_of(dir: &Vector3<f64>) -> usize {
    let axis = dir.iamax();
    let face = 2 * axis + usize::from(dir[axis] < 0.0);
    let (u, v) = (dir[(axis + 1) % 3], dir[(axis + 2) % 3]);
    let step = |t: f64| {
        let t = (t / dir[axis].abs() + 1.0) * 0.5 * SIDE as f64;
        (t as usize).min(SIDE - 1)
    };
    (face * SIDE + step(u)) * SIDE + step(v)
}

/// The direction through the centre of cell `cell` ([`cell_of`]), not normalised.
pub fn centre(cell: usize) -> Vector3<f64> {
    let (face, rest) = (cell / (SIDE * SIDE), cell % (SIDE * SIDE));
    let middle = |i: usize| (i as f64 + 0.5) / SIDE as f64 * 2.0 - 1.0;
    let (axis, sign) = (face / 2, if face % 2 == 0 { 1.0 } else { -1.0 });
    let mut dir = Vector3::zeros();
    dir[axis] = sign;
    dir[(axis + 1) % 3] = middle(rest / SIDE);
    dir[(axis + 2) % 3] = middle(rest % SIDE);
    dir
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_cell_holds_its_centre() {
        for cell in 0..CELLS {
            assert_eq!(cell_of(&centre(cell)), cell);
            assert_eq!(cell_of(&(centre(cell) * 3.5)), cell);
        }
        assert!(cell_of(&Vector3::zeros()) < CELLS);
        assert!(cell_of(&Vector3::new(f64::NAN, 1.0, 0.0)) < CELLS);
    }
}
