//! Guided lessons: the course as data (assets/lessons.json), the learner's progress and the
//! lessons' widgets.

pub mod course;
pub mod lesson_progress;
pub mod lessons_view;
