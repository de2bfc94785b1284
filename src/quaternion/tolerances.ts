/**
 * The sizes below which a number counts as zero, one per decision, each named for what it
 * decides. Products of unit quaternions carry rounding of about 1e−16; the inputs a person
 * makes with a slider or a link differ from a degenerate case by far more (a 0.1° step moves a
 * sine by 1.7e−3). Each threshold sits between the two, at the size its decision needs.
 */

/**
 * A cylinder or cone radius below this is zero: the surface is drawn as its axis line and the
 * readouts name the degenerate case. The readouts show 4 decimals, so such a radius reads 0.0000.
 */
export const ZERO_RADIUS = 1e-4;

/**
 * A part of the 2+2 split (6.7), q₀₃ = w + k z or q₁₂ = x + k y, shorter than this counts as 0
 * and has no angle: its polar form r e^{kθ} is written 0, with "angle undefined". Every chapter
 * that shows such a polar form uses this one threshold. The readouts show 4 decimals, so a part
 * this short reads 0.0000, and its angle would be rounding noise that a change in the sixth
 * decimal of an axis turns by 180°.
 */
export const ZERO_PART = 5e-5;

/**
 * Gimbal lock: an Euler middle angle within this many radians of its lock (±90° for
 * Tait–Bryan orders, 0° or 180° for proper ones) counts as locked, and the first and third
 * angles are no longer told apart (one of them is set to 0 by convention). The middle angle
 * itself is computed to about 1e−16 everywhere. Off the lock by δ, the first and third angles
 * carry rounding of about 1e−16/δ, so at this size at most 1e−9 rad; inside it, setting one to 0
 * changes the rebuilt rotation by at most about δ. A slider step of 0.1° (1.7e−3 rad) never
 * lands inside it except on the lock itself.
 */
export const GIMBAL_LOCK = 1e-7;

/**
 * A pasted 3×3 matrix is accepted as a rotation when every entry of MᵀM − I is at most this in
 * size (and det M > 0). A rotation matrix printed to d decimals has each entry off by at most
 * ε = ½·10⁻ᵈ, which moves an entry of MᵀM by at most 2√3·ε + 3ε² ≈ 1.73·10⁻ᵈ (its columns are
 * unit vectors). So this accepts any rotation printed to 3 decimals or more (0.707 for √½ gives
 * 3·10⁻⁴), while a scale by 1.002, a shear or a mistyped digit is refused. Within it, the
 * matrix is read as the rotation of its nearest unit quaternion.
 */
export const ORTHONORMAL_MATRIX = 2e-3;
