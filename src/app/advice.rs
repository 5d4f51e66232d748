//! For the web page's prediction of one sequence: the prediction and, when the sequence is
//! predicted to fall, its repairs, so that the page shows both from one use case.

use super::App;
use super::error::{Error, FieldError, Result};
use super::predictions::{self, ParamsInput, Prediction, PredictionRequest, PredictionResponse};
use super::repairs::{self, RepairRequest, RepairResponse};
use profeasm_core::domain::Name;

/// What the page offers instead of a sequence.
#[derive(Debug)]
pub enum Repairs {
    /// It is predicted to stand: none were sought.
    NotSought,
    /// What `POST …/repairs` answers for it, with the repairs' default count.
    Found(RepairResponse),
    /// Its task cannot be told from its primitives' labels (one carries several, or none).
    Untold(Vec<FieldError>),
}

/// A sequence's prediction and what may replace it.
#[derive(Debug)]
pub struct Advice {
    /// The prediction, as `POST …/predictions` answers it (every field).
    pub prediction: PredictionResponse,
    /// Its repairs, when it falls.
    pub repairs: Repairs,
}

/// Predicts `sequence` and, when it falls, repairs it, both with `params`; missing
/// recordings are refused, not simulated.
#[tracing::instrument(skip(app))]
pub async fn advise(
    app: &App,
    robot: &str,
    sequence: Vec<Name>,
    params: ParamsInput,
) -> Result<Advice> {
    let request = PredictionRequest::listed(vec![sequence.clone()], params.clone());
    let prediction = match predictions::predict(app, robot, request).await? {
        Prediction::Predicted(response) => response,
        Prediction::Queued(_) => {
            return Err(Error::internal(
                "a prediction that refuses missing recordings queued jobs",
            ));
        }
    };
    let falls = prediction.results.iter().any(|r| r.falls);
    let repairs = if !falls {
        Repairs::NotSought
    } else {
        match repairs::repair(app, robot, RepairRequest::of(sequence, None, params)).await {
            Ok(found) => Repairs::Found(found),
            // The prediction stands on its own; the page says why no repair is offered.
            Err(Error::Invalid(errors)) => Repairs::Untold(errors),
            Err(other) => return Err(other),
        }
    };
    Ok(Advice {
        prediction,
        repairs,
    })
}
