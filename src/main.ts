// PLACEHOLDER: the browser entry (issue #5 owns this file).
