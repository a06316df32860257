//! Status codes, log categories and the error value the safe layer returns.

/// fmi2Status and fmi3Status (the same values), as this FMU produces them (never received
/// from C).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Status {
    Ok = 0,
    Warning = 1,
    Discard = 2,
    Error = 3,
    Fatal = 4,
}

/// The log categories declared in the model description.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Category {
    Events,
    StatusWarning,
    StatusError,
    StatusFatal,
    All,
}

impl Category {
    pub const ALL: [Category; 5] = [
        Category::Events,
        Category::StatusWarning,
        Category::StatusError,
        Category::StatusFatal,
        Category::All,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Category::Events => "logEvents",
            Category::StatusWarning => "logStatusWarning",
            Category::StatusError => "logStatusError",
            Category::StatusFatal => "logStatusFatal",
            Category::All => "logAll",
        }
    }

    /// Its position in [`Category::ALL`].
    pub fn index(self) -> usize {
        self as usize
    }

    /// The categories that report a status (warning, discard, error, fatal) rather than
    /// debug information.
    pub fn is_status(self) -> bool {
        match self {
            Category::StatusWarning | Category::StatusError | Category::StatusFatal => true,
            Category::Events | Category::All => false,
        }
    }

    pub fn from_name(name: &str) -> Option<Category> {
        Category::ALL.into_iter().find(|c| c.name() == name)
    }

    pub fn for_status(status: Status) -> Category {
        match status {
            Status::Ok => Category::Events,
            Status::Warning | Status::Discard => Category::StatusWarning,
            Status::Error => Category::StatusError,
            Status::Fatal => Category::StatusFatal,
        }
    }
}

/// Why a call did not succeed, and with which status.
#[derive(Debug, Clone, PartialEq)]
pub struct Failure {
    pub status: Status,
    pub message: String,
}

impl Failure {
    pub fn error(message: impl Into<String>) -> Failure {
        Failure {
            status: Status::Error,
            message: message.into(),
        }
    }

    /// Discard: a value refused by a setter or a step not completed (the state policy says
    /// what each means to the state).
    pub fn discard(message: impl Into<String>) -> Failure {
        Failure {
            status: Status::Discard,
            message: message.into(),
        }
    }

    /// A value reference that names no variable of the type the function takes.
    pub fn unknown_reference(type_name: &str, vr: u32) -> Failure {
        let article = match type_name.starts_with(['A', 'E', 'I', 'O']) {
            true => "an",
            false => "a",
        };
        Failure::error(format!(
            "{vr} is not the value reference of {article} {type_name} variable"
        ))
    }

    /// The same, for a type the unit has no variable of at all.
    pub fn no_variables_of(type_name: &str, vr: u32) -> Failure {
        let mut failure = Failure::unknown_reference(type_name, vr);
        failure.message.push_str(" (there are none)");
        failure
    }

    pub fn unsupported(why: &str) -> Failure {
        Failure::error(format!("not supported by BrakeContact: {why}"))
    }
}

pub type FmiResult<T = Status> = Result<T, Failure>;
