//! The five-point central difference the derivative tests check exact derivatives against.

#![allow(dead_code)]

use std::ops::{Add, Div, Mul, Sub};

/// f′(x) by the five-point central difference with step h, whose error is of h⁴:
/// (f(x − 2h) − f(x + 2h) + 8·(f(x + h) − f(x − h))) / 12h.
pub fn five_point<T>(f: impl Fn(f64) -> T, x: f64, h: f64) -> T
where
    T: Copy + Add<Output = T> + Sub<Output = T> + Mul<f64, Output = T> + Div<f64, Output = T>,
{
    (f(x - 2.0 * h) - f(x + 2.0 * h) + (f(x + h) - f(x - h)) * 8.0) / (12.0 * h)
}
