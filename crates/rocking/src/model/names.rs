//! The analysis options by name, as model files and the command line spell them:
//! [`FromStr`] and the list of every value for [`Kind`], [`Law`], [`OverturnAngle`] and
//! [`Restitution`] (whose `name()`s are beside their definitions).

use std::fmt;
use std::str::FromStr;

use super::{Kind, Law, OverturnAngle, Restitution};
use crate::error::ModelError;

/// A name that is none of an option's values.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct UnknownName {
    /// The option, as files name it (`kind`, `law`, `overturn_angle`, `restitution`), or the
    /// quantity named (`pulse shape`, `quantity`).
    pub option: &'static str,
    /// The name given.
    pub given: String,
    /// The names the option takes, in the documented order.
    pub expected: Vec<&'static str>,
}

impl fmt::Display for UnknownName {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let (last, rest) = self.expected.split_last().unwrap_or((&"", &[]));
        let list = if rest.is_empty() {
            (*last).to_string()
        } else {
            format!("{} or {last}", rest.join(", "))
        };
        write!(f, "unknown {} `{}`: expected {list}", self.option, self.given)
    }
}

impl std::error::Error for UnknownName {}

/// The value of `all` whose `name` is `s`: the one `FromStr` of every option by name.
pub(crate) fn by_name<T: Copy>(
    option: &'static str,
    all: &[T],
    name: fn(T) -> &'static str,
    s: &str,
) -> Result<T, UnknownName> {
    all.iter().copied().find(|v| name(*v) == s).ok_or_else(|| UnknownName {
        option,
        given: s.to_string(),
        expected: all.iter().map(|v| name(*v)).collect(),
    })
}

impl Kind {
    /// Every kind, in the documented order.
    pub const ALL: [Kind; 3] = [Kind::Flexible, Kind::Rigid, Kind::Fixed];
}

impl FromStr for Kind {
    type Err = UnknownName;
    /// `flexible`, `rigid` or `fixed`.
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        by_name("kind", &Kind::ALL, Kind::name, s)
    }
}

impl Law {
    /// Every law, in the documented order.
    pub const ALL: [Law; 3] = [Law::Nonlinear, Law::Linear, Law::Housner];
}

impl FromStr for Law {
    type Err = UnknownName;
    /// `nonlinear`, `linear` or `housner`.
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        by_name("law", &Law::ALL, Law::name, s)
    }
}

impl OverturnAngle {
    /// Every overturning angle, in the documented order.
    pub const ALL: [OverturnAngle; 3] = [OverturnAngle::Fall, OverturnAngle::Alpha, OverturnAngle::ThetaCr];
}

impl FromStr for OverturnAngle {
    type Err = UnknownName;
    /// `fall`, `alpha` or `theta-cr`.
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        by_name("overturn_angle", &OverturnAngle::ALL, OverturnAngle::name, s)
    }
}

impl Restitution {
    /// The rules that have a name (a value is given as a number).
    pub const NAMED: [Restitution; 2] = [Restitution::Momentum, Restitution::Paper];

    /// The rule named `s` (`momentum` or `paper`), not a number.
    pub fn named(s: &str) -> Result<Self, UnknownName> {
        let name = |r: Restitution| r.name().unwrap_or("");
        by_name("restitution", &Restitution::NAMED, name, s)
    }

    /// The name of a named rule (`momentum`, `paper`); `None` for a value.
    pub fn name(self) -> Option<&'static str> {
        match self {
            Restitution::Momentum => Some("momentum"),
            Restitution::Paper => Some("paper"),
            Restitution::Value(_) => None,
        }
    }
}

/// Why a text is not a coefficient-of-restitution rule.
#[derive(Debug, Clone, PartialEq)]
pub enum ParseRestitutionError {
    /// Neither a name nor a number.
    NotARule(String),
    /// A number outside (0, 1].
    OutOfRange(ModelError),
}

impl fmt::Display for ParseRestitutionError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ParseRestitutionError::NotARule(s) => {
                write!(f, "`{s}`: expected momentum, paper or a number in (0, 1]")
            }
            ParseRestitutionError::OutOfRange(e) => e.fmt(f),
        }
    }
}

impl std::error::Error for ParseRestitutionError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            ParseRestitutionError::NotARule(_) => None,
            ParseRestitutionError::OutOfRange(e) => Some(e),
        }
    }
}

impl FromStr for Restitution {
    type Err = ParseRestitutionError;
    /// `momentum`, `paper`, or a number γ in (0, 1].
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        if let Ok(r) = Restitution::named(s) {
            return Ok(r);
        }
        let v: f64 = s.parse().map_err(|_| ParseRestitutionError::NotARule(s.to_string()))?;
        Restitution::value(v).map_err(ParseRestitutionError::OutOfRange)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_name_parses_back_to_its_value() {
        for k in Kind::ALL {
            assert_eq!(k.name().parse::<Kind>(), Ok(k));
        }
        for l in Law::ALL {
            assert_eq!(l.name().parse::<Law>(), Ok(l));
        }
        for o in OverturnAngle::ALL {
            assert_eq!(o.name().parse::<OverturnAngle>(), Ok(o));
        }
        for r in Restitution::NAMED {
            assert_eq!(r.name().unwrap().parse::<Restitution>(), Ok(r));
        }
        assert_eq!("0.5".parse::<Restitution>(), Ok(Restitution::Value(0.5)));
    }

    #[test]
    fn unknown_names_list_the_expected_ones() {
        let e = "elastic".parse::<Kind>().unwrap_err();
        assert_eq!(
            e.to_string(),
            "unknown kind `elastic`: expected flexible, rigid or fixed"
        );
        assert!(matches!(
            "1.5".parse::<Restitution>(),
            Err(ParseRestitutionError::OutOfRange(_))
        ));
        assert!(matches!(
            "x".parse::<Restitution>(),
            Err(ParseRestitutionError::NotARule(_))
        ));
    }
}
