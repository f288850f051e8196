/* The FMI 2.0 logger is C-variadic; stable Rust cannot define such a function, so this shim
 * formats the message with vsnprintf and hands the text to Rust (fmi_import_log_sink). */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

extern void fmi_import_log_sink(void *env, const char *instance, int status, const char *category, const char *text);

void fmi_import_fmi2_logger(void *env, const char *instance, int status, const char *category, const char *message, ...) {
    char small[1024];
    va_list ap;
    va_start(ap, message);
    int n = message ? vsnprintf(small, sizeof small, message, ap) : 0;
    va_end(ap);
    if (!message) {
        fmi_import_log_sink(env, instance, status, category, "(NULL message)");
        return;
    }
    if (n < 0) {
        fmi_import_log_sink(env, instance, status, category, message);
        return;
    }
    if ((size_t)n < sizeof small) {
        fmi_import_log_sink(env, instance, status, category, small);
        return;
    }
    char *big = malloc((size_t)n + 1);
    if (!big) {
        fmi_import_log_sink(env, instance, status, category, small);
        return;
    }
    va_start(ap, message);
    vsnprintf(big, (size_t)n + 1, message, ap);
    va_end(ap);
    fmi_import_log_sink(env, instance, status, category, big);
    free(big);
}
