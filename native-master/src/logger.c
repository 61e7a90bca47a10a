/* The FMI 2.0 logger callback is variadic (the message is a printf format); stable Rust cannot
 * define a variadic function, so this shim formats the message and hands the text to a Rust
 * sink. The component environment points to a struct LoggerEnv owned by the master. */
#include <stdarg.h>
#include <stdio.h>

typedef void (*fmu_cosim_sink)(void *user, const char *instance, int status, const char *category,
                               const char *text);

struct LoggerEnv {
    fmu_cosim_sink sink;
    void *user;
};

void fmu_cosim_logger(void *env, const char *instance, int status, const char *category,
                      const char *message, ...) {
    char text[4096];
    va_list args;
    va_start(args, message);
    vsnprintf(text, sizeof text, message ? message : "", args);
    va_end(args);
    struct LoggerEnv *e = (struct LoggerEnv *)env;
    if (e && e->sink) {
        e->sink(e->user, instance ? instance : "", status, category ? category : "", text);
    }
}
