//! Unit names and their base units: a name such as `N.m.s/rad` or `rad/(kg.m2)` is read as a
//! product of SI symbols with integer exponents (`.` multiplies, `/` divides by the factor that
//! follows, a trailing integer is an exponent, parentheses group), so that `<UnitDefinitions>`
//! is written from the names and cannot disagree with them.

/// The base units of FMI's `<BaseUnit>`, in its attribute order.
pub const BASE: [&str; 8] = ["kg", "m", "s", "A", "K", "mol", "cd", "rad"];

/// Exponents of the base units, in the order of [`BASE`].
pub type Exponents = [i32; 8];

/// The base units of one symbol.
fn symbol(name: &str) -> Option<Exponents> {
    let mut e = [0; 8];
    match name {
        "1" => {}
        // The newton: kg·m·s⁻².
        "N" => {
            e[0] = 1;
            e[1] = 1;
            e[2] = -2;
        }
        s => e[BASE.iter().position(|b| *b == s)?] = 1,
    }
    Some(e)
}

fn add(a: &mut Exponents, b: &Exponents, sign: i32) {
    for (x, y) in a.iter_mut().zip(b) {
        *x += sign * y;
    }
}

/// The exponents of the unit `name`, or why it cannot be read.
pub fn parse(name: &str) -> Result<Exponents, String> {
    let mut chars = name.chars().peekable();
    let e = product(&mut chars, name)?;
    match chars.next() {
        None => Ok(e),
        Some(c) => Err(format!("unit '{name}': unexpected '{c}'")),
    }
}

type Chars<'a> = std::iter::Peekable<std::str::Chars<'a>>;

/// factor (('.' | '/') factor)*
fn product(chars: &mut Chars, name: &str) -> Result<Exponents, String> {
    let mut e = factor(chars, name)?;
    while let Some(&c) = chars.peek() {
        let sign = match c {
            '.' => 1,
            '/' => -1,
            _ => break,
        };
        chars.next();
        let f = factor(chars, name)?;
        add(&mut e, &f, sign);
    }
    Ok(e)
}

/// '(' product ')' | symbol exponent?
fn factor(chars: &mut Chars, name: &str) -> Result<Exponents, String> {
    if chars.peek() == Some(&'(') {
        chars.next();
        let e = product(chars, name)?;
        return match chars.next() {
            Some(')') => Ok(e),
            _ => Err(format!("unit '{name}': a '(' is not closed")),
        };
    }
    let mut sym = String::new();
    while let Some(&c) = chars.peek() {
        if c.is_ascii_alphabetic() || (sym.is_empty() && c == '1') {
            sym.push(c);
            chars.next();
        } else {
            break;
        }
    }
    let mut exponent = String::new();
    while let Some(&c) = chars.peek() {
        if c.is_ascii_digit() || (exponent.is_empty() && c == '-') {
            exponent.push(c);
            chars.next();
        } else {
            break;
        }
    }
    let base = symbol(&sym).ok_or_else(|| format!("unit '{name}': unknown symbol '{sym}'"))?;
    let power: i32 = if exponent.is_empty() {
        1
    } else {
        exponent
            .parse()
            .map_err(|_| format!("unit '{name}': bad exponent '{exponent}'"))?
    };
    let mut e = [0; 8];
    add(&mut e, &base, power);
    Ok(e)
}

/// The `<BaseUnit .../>` attributes of `e` (empty for a dimensionless unit).
pub fn base_unit_attributes(e: &Exponents) -> String {
    BASE.iter()
        .zip(e)
        .filter(|(_, x)| **x != 0)
        .map(|(b, x)| format!(" {b}=\"{x}\""))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_units_of_the_models_read_as_their_si_products() {
        let cases: [(&str, Exponents); 8] = [
            ("1", [0; 8]),
            ("rad/s2", [0, 0, -2, 0, 0, 0, 0, 1]),
            ("N.m", [1, 2, -2, 0, 0, 0, 0, 0]),
            ("N.m.s/rad", [1, 2, -1, 0, 0, 0, 0, -1]),
            ("kg.m2", [1, 2, 0, 0, 0, 0, 0, 0]),
            ("1/s4", [0, 0, -4, 0, 0, 0, 0, 0]),
            ("rad/(kg.m2)", [-1, -2, 0, 0, 0, 0, 0, 1]),
            ("rad2/(kg2.m4)", [-2, -4, 0, 0, 0, 0, 0, 2]),
        ];
        for (name, e) in cases {
            assert_eq!(parse(name), Ok(e), "{name}");
        }
        assert_eq!(
            base_unit_attributes(&parse("N.m.s/rad").unwrap()),
            r#" kg="1" m="2" s="-1" rad="-1""#
        );
    }

    #[test]
    fn malformed_names_are_refused() {
        for bad in ["", "Nm", "rad/(s", "m^2", "rad/s2x", "furlong"] {
            assert!(parse(bad).is_err(), "{bad}");
        }
    }
}
