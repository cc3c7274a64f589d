//! One computation of a cell: the inputs checked, then one construction
//! per pass (in units of the cutoff, then, for a cell much smaller than
//! the cutoff, in units of its own size), each clipping the starting cube
//! by the candidate planes nearest first and measuring the result.

use super::candidates::Inputs;
use super::{Cell, Tessellation, MAX_INPUTS, MAX_PASSES, MAX_SORTED, RESCALE};
use crate::error::{finite_vec, non_negative, positive, Error};
use crate::geometry::Wall;
use crate::real::Real;
use crate::vector::Vec3;

impl<T: Real> Cell<T> {
    /// Computes the cell of the particle at `centre` with radius `radius`
    /// from its neighbours (centres `centres[k]`, radii `radii[k]`) and
    /// `walls`.
    ///
    /// - `tessellation`: bisector or radical planes (see the module docs).
    /// - `centre` (m), `radius` (m, >= 0; used only by
    ///   [`Tessellation::Radical`]).
    /// - `centres`, `radii`: the neighbours, in any order, duplicates and
    ///   the particle itself allowed. `radii` must have the length of
    ///   `centres`, or be empty in [`Tessellation::Voronoi`].
    /// - `walls`: plane walls; the cell lies on the side their normals
    ///   point into. The normals need not be unit vectors.
    /// - `cutoff` (m, > 0): the host's promise that every particle whose
    ///   centre lies within `cutoff` of `centre` is listed. It sets the
    ///   starting cube (half-width `cutoff`), the unit of the internal
    ///   coordinates and the tolerance, and is what [`Cell::is_complete`]
    ///   compares with. Choose it near the security distance (about
    ///   `3 R` in a dense monodisperse packing): with a cutoff more than 16
    ///   times the cell's largest vertex distance the cell is built again in
    ///   its own units (about twice the work).
    ///
    /// Errors: [`Error::NonFinite`] for any non-finite input,
    /// [`Error::OutOfDomain`] for a negative radius, a cutoff <= 0 or so
    /// large that the starting cube's volume could overflow (`(8 cutoff)^3`
    /// beyond the range of `T`: above 8.7e11 m in f32, 7.0e101 m in f64),
    /// a zero wall normal, [`Error::Inconsistent`] for mismatched lengths,
    /// [`Error::Capacity`] beyond [`MAX_INPUTS`] inputs or [`MAX_FACES`]
    /// faces. After an error the cell is empty (volume 0, no faces).
    #[allow(clippy::too_many_arguments)]
    pub fn compute(
        &mut self,
        tessellation: Tessellation,
        centre: Vec3<T>,
        radius: T,
        centres: &[Vec3<T>],
        radii: &[T],
        walls: &[Wall<T>],
        cutoff: T,
    ) -> Result<(), Error> {
        let n = centres.len();
        if radii.len() != n && !(radii.is_empty() && tessellation == Tessellation::Voronoi) {
            self.valid = 0;
            return Err(Error::Inconsistent);
        }
        self.compute_with(
            tessellation,
            centre,
            radius,
            n,
            |k| {
                let c = *centres.get(k)?;
                Some((c, radii.get(k).copied().unwrap_or(T::ZERO)))
            },
            walls,
            cutoff,
        )
    }

    /// As [`Cell::compute`], with the neighbours read through
    /// `neighbour(k)` for `k < count`, which returns the centre and radius
    /// of neighbour `k`, or `None` (giving [`Error::Inconsistent`]), e.g. to
    /// read the host's global arrays through an index list. It is called
    /// once or twice per neighbour and pass (more passes: beyond 256
    /// candidates, and for a cell rebuilt in its own units).
    #[allow(clippy::too_many_arguments)]
    pub fn compute_with<F>(
        &mut self,
        tessellation: Tessellation,
        centre: Vec3<T>,
        radius: T,
        count: usize,
        neighbour: F,
        walls: &[Wall<T>],
        cutoff: T,
    ) -> Result<(), Error>
    where
        F: Fn(usize) -> Option<(Vec3<T>, T)>,
    {
        self.valid = 0;
        let r = self.build(
            tessellation,
            centre,
            radius,
            count,
            neighbour,
            walls,
            cutoff,
        );
        match r {
            Ok(()) => {
                self.valid = 1;
                Ok(())
            }
            Err(e) => Err(e),
        }
    }

    #[allow(clippy::too_many_arguments)]
    fn build<F>(
        &mut self,
        tessellation: Tessellation,
        centre: Vec3<T>,
        radius: T,
        count: usize,
        neighbour: F,
        walls: &[Wall<T>],
        cutoff: T,
    ) -> Result<(), Error>
    where
        F: Fn(usize) -> Option<(Vec3<T>, T)>,
    {
        finite_vec(centre)?;
        non_negative(radius)?;
        positive(cutoff)?;
        // A cutoff whose starting cube's volume (or the error floor of the
        // linearised volume, below 60 cutoff^3) would overflow: (8
        // cutoff)^3 finite, up to 8.7e11 m in f32, 7.0e101 m in f64.
        let cube = cutoff * cutoff * cutoff * T::c(512.0);
        if cutoff < T::MIN_POSITIVE || !cube.is_finite() {
            return Err(Error::OutOfDomain);
        }
        let total = count.checked_add(walls.len()).ok_or(Error::Capacity)?;
        if total > MAX_INPUTS {
            return Err(Error::Capacity);
        }
        let mut inputs = Inputs {
            tessellation,
            centre,
            radius,
            inv: T::ONE / cutoff,
            count,
            neighbour,
            walls,
            unresolved: core::cell::Cell::new(false),
        };
        self.radical = (tessellation == Tessellation::Radical) as u32;
        self.centre = centre;
        self.radius = radius;
        self.cutoff = cutoff;
        self.coarse = 0;
        self.n_inputs_neighbours = count;
        // The cell in units of the cutoff; when it comes out much smaller
        // than the cutoff, again in units of its own size (so that the
        // tolerance is relative to the cell), until it is not. A rescaled
        // cell whose starting cube survives means that the coarser pass was
        // wrong by more than its margin: the coarser cell is kept and
        // reported incomplete.
        let mut unit = cutoff;
        let mut coarser = cutoff;
        let mut coarse = true;
        for pass in 0..MAX_PASSES {
            self.clip(&mut inputs, unit, total)?;
            if self.empty == 0 && self.bound != 0 && pass > 0 {
                self.clip(&mut inputs, coarser, total)?;
                break;
            }
            if self.empty == 0 && self.bound != 0 {
                coarse = false;
                break;
            }
            // An empty cell is trusted unless the plane that emptied it lies
            // far nearer to the centre than the starting cube (in these
            // units the emptiness is then rounding): then it is computed
            // again in units of that distance.
            let r = if self.empty != 0 {
                self.emptied_at
            } else {
                self.r2max.sqrt()
            };
            if r * T::c(RESCALE) >= T::ONE {
                coarse = false;
                break;
            }
            // The cell lies within r of the centre up to the rounding of
            // this pass (a few eps in these units): a cube of half-width
            // 2 r plus 16 tolerances holds it.
            let next = unit * (r * T::TWO + T::c(16.0) * Self::tol());
            if next < T::MIN_POSITIVE || !next.is_finite() {
                break;
            }
            coarser = unit;
            unit = next;
        }
        self.coarse = (coarse || inputs.unresolved.get()) as u8;
        Ok(())
    }

    /// One construction of the cell with the starting cube of half-width
    /// `unit`, which is also the length unit: every input validated, the
    /// candidates that can reach the cube clipped nearest first.
    fn clip<F>(&mut self, inputs: &mut Inputs<'_, T, F>, unit: T, total: usize) -> Result<(), Error>
    where
        F: Fn(usize) -> Option<(Vec3<T>, T)>,
    {
        inputs.inv = T::ONE / unit;
        inputs.unresolved.set(false);
        self.scale = unit;
        self.degenerate = 0;
        self.weights = 0;
        self.init_cube();
        // The nearest MAX_SORTED candidates, clipped in order; when there
        // were more, the next MAX_SORTED beyond the farthest clipped, and
        // so on, until no plane can reach the cell: every plane is tried in
        // the same total order whatever the length and order of the lists.
        let (mut len, mut overflow) = self.gather(inputs, total, None)?;
        loop {
            let exhausted = self.clip_sorted(len)?;
            if !(exhausted && overflow) || self.empty != 0 {
                break;
            }
            // SAFETY: `overflow` means that `gather` filled every slot of
            // `order` and `cand`.
            let after = unsafe { self.cand.get(self.order.get(MAX_SORTED - 1).slot as usize) };
            (len, overflow) = self.gather(inputs, total, Some(after))?;
            if len == 0 {
                break;
            }
        }
        if self.empty == 0 {
            self.finish();
        }
        Ok(())
    }
}
